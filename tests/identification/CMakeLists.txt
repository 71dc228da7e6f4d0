# nhms-identify on synthetic rigs (docs/identification.md): the shipped model with parameters
# changed by tens of percent and realistic sensors, a closed-loop excitation log, the fit.
# The three rigs' fits (about a minute of CPU each in Release) run in the plain build only: under
# the sanitizers they would take most of the test timeout, and the plant code they replay is
# sanitized by the other tests.
nhms_add_test(identification_test SOURCES identification_test.cc
  LIBS nhms_identification nhms_excitation nhms_experiment nhms_test_support
  NOT_SANITIZED "ThreeRigs/*")
add_dependencies(identification_test nhms-identify)
