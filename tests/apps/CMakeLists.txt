# Tests of the programs: the real binaries from NHMS_BIN_DIR over udpm.

# The real programs over udpm (ports 7620-7659, 7691-7693 and 7781-7789, one per test), run from
# NHMS_BIN_DIR.
set(NHMS_PROGRAMS nhms-sim nhms-ctrl nhms-setpoint nhms-run)

nhms_add_test(lcm_programs_test SOURCES lcm_programs_test.cc default_url_test.cc process_table.cc
  run_figures.cc LIBS nhms_experiment nhms_test_support)
add_dependencies(lcm_programs_test ${NHMS_PROGRAMS})
nhms_add_test(lcm_realtime_test SOURCES lcm_realtime_test.cc
  LIBS nhms_experiment nhms_test_support)
add_dependencies(lcm_realtime_test ${NHMS_PROGRAMS})
nhms_add_test(scenario_file_test SOURCES scenario_file_test.cc LIBS nhms_experiment nhms_test_support)
add_dependencies(scenario_file_test ${NHMS_PROGRAMS})
# Isolation of experiments on one URL (docs/interfaces.md): ports 7781-7783 (lcm_realtime_test has 7784).
nhms_add_test(isolation_test SOURCES isolation_test.cc run_figures.cc
  LIBS nhms_experiment nhms_test_support)
add_dependencies(isolation_test ${NHMS_PROGRAMS})
