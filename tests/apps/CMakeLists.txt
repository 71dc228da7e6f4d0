# Tests of the programs: the real binaries from NHMS_BIN_DIR over udpm.

# The real programs over udpm (ports 7620-7659, 7691-7693, 7781-7789 and 7801-7806, one per test), run from
# NHMS_BIN_DIR.
set(NHMS_PROGRAMS nhms-sim nhms-ctrl nhms-setpoint nhms-run)

nhms_add_test(lcm_programs_test SOURCES lcm_programs_test.cc default_url_test.cc process_table.cc
  run_figures.cc LIBS nhms_experiment nhms_test_support
  WALL_CLOCK "LcmProgramsTest.SimInRealtime*:LcmProgramsTest.CtrlAndSimStop*:LcmProgramsTest.ALoadFollows*:LcmProgramsTest.TheRigSequence*")
add_dependencies(lcm_programs_test ${NHMS_PROGRAMS})
nhms_add_test(lcm_realtime_test SOURCES lcm_realtime_test.cc
  LIBS nhms_experiment nhms_test_support
  WALL_CLOCK "RealtimeLoopTest.Holds*:RealtimeLoopTest.BadCommands*")
add_dependencies(lcm_realtime_test ${NHMS_PROGRAMS})
nhms_add_test(scenario_file_test SOURCES scenario_file_test.cc LIBS nhms_experiment nhms_test_support
  WALL_CLOCK "ScenarioFileTest.SetpointsBeyondTheStroke*")
add_dependencies(scenario_file_test ${NHMS_PROGRAMS})
# Isolation of experiments on one URL (docs/interfaces.md): ports 7781-7783 (lcm_realtime_test has 7784).
nhms_add_test(isolation_test SOURCES isolation_test.cc run_figures.cc
  LIBS nhms_experiment nhms_test_support
  WALL_CLOCK "IsolationTest.ARigHolding*:IsolationTest.ASecondController*")
add_dependencies(isolation_test ${NHMS_PROGRAMS})

# nhms-run --controller-command: an outside controller, the Python PI among them (ports 7801-7806).
nhms_add_test(outside_controller_test SOURCES outside_controller_test.cc run_figures.cc
  LIBS nhms_experiment nhms_test_support)
add_dependencies(outside_controller_test ${NHMS_PROGRAMS} nhms_lcm_types_python)
target_compile_definitions(outside_controller_test PRIVATE
  NHMS_PYTHON_WITH_LCM="${NHMS_PYTHON_WITH_LCM}" NHMS_LCM_PYTHON_DIR="${NHMS_LCM_PYTHON_DIR}")
