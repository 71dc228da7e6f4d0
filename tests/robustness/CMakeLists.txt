# The bad-input suite (bad_input_test.cc lists every case and where it is tested): the real
# programs from NHMS_BIN_DIR on bad files, diverging runs, and messages that do not decode.
nhms_add_test(robustness_test
  SOURCES
    bad_input_test.cc
    divergence_test.cc
    robustness_support.cc
    undecodable_message_test.cc
    ../plant/plant_test_support.cc
  LIBS nhms_plant nhms_control nhms_transport nhms_monitor)
add_dependencies(robustness_test nhms-sim nhms-run)
