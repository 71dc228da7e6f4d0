# Tests of whole experiments: the in-process closed loop on the paper scenario.
nhms_add_test(experiment_test
  SOURCES
    closed_loop_test.cc
  LIBS nhms_experiment)
