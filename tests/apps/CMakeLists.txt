# Tests of the programs: the real binaries from NHMS_BIN_DIR over udpm.

# The real programs over udpm (ports 7620-7659, 7691-7693, 7781-7789, 7801-7806, 7811-7812 and
# 7871-7872, one per test), run from NHMS_BIN_DIR.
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
# `stable` judged on every hold (docs/control.md): the real nhms-run, in process.
nhms_add_test(stability_holds_test SOURCES stability_holds_test.cc LIBS nhms_test_support
  nlohmann_json::nlohmann_json)
add_dependencies(stability_holds_test nhms-run)
# Isolation of experiments on one URL (docs/interfaces.md): ports 7781-7783 (lcm_realtime_test has 7784).
nhms_add_test(isolation_test SOURCES isolation_test.cc run_figures.cc
  LIBS nhms_experiment nhms_test_support
  WALL_CLOCK "IsolationTest.ARigHolding*:IsolationTest.ASecondController*")
add_dependencies(isolation_test ${NHMS_PROGRAMS})

# Authenticated messages against a forger without the key, and an --insecure rig (ports 7811-7812).
nhms_add_test(impersonation_test SOURCES impersonation_test.cc run_figures.cc
  LIBS nhms_experiment nhms_test_support WALL_CLOCK "ImpersonationTest.*")
add_dependencies(impersonation_test ${NHMS_PROGRAMS})

# nhms-run --controller-command: an outside controller, the Python PI among them (ports 7801-7806).
nhms_add_test(outside_controller_test SOURCES outside_controller_test.cc run_figures.cc
  LIBS nhms_experiment nhms_test_support)
add_dependencies(outside_controller_test ${NHMS_PROGRAMS} nhms_lcm_types_python)
target_compile_definitions(outside_controller_test PRIVATE
  NHMS_PYTHON_WITH_LCM="${NHMS_PYTHON_WITH_LCM}" NHMS_LCM_PYTHON_DIR="${NHMS_LCM_PYTHON_DIR}")

# The programs' flag defaults are the library's option structs' (no LCM).
nhms_add_test(flag_defaults_test SOURCES flag_defaults_test.cc LIBS nhms_experiment
  nhms_test_support)
add_dependencies(flag_defaults_test nhms-sim)
