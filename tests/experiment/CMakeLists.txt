# Tests of whole experiments: the trace assembler (unit), the in-process closed loop on the paper
# scenario and on scenario files, its event log.
nhms_add_test(experiment_test
  SOURCES
    closed_loop_test.cc
    csv_scenario_run_test.cc
    simulated_time_log_test.cc
    trace_assembler_test.cc
  LIBS nhms_experiment nhms_figures nhms_monitor nhms_test_support)
