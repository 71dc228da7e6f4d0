# The bad-input suite (bad_input_test.cc lists every case and where it is tested): the real
# programs from NHMS_BIN_DIR on bad files, diverging runs, and messages that do not decode, in
# memory and over udpm (ports 7680-7689 and 7697, one per test); outputs that would overwrite inputs,
# failed writes and inputs past their limits (outputs_and_limits_test.cc).
nhms_add_test(robustness_test
  SOURCES
    bad_input_test.cc
    divergence_test.cc
    exit_code_contract_test.cc
    live_traffic_test.cc
    outputs_and_limits_test.cc
    undecodable_message_test.cc
  LIBS nhms_plant nhms_control nhms_transport nhms_monitor nhms_experiment nhms_test_support)
add_dependencies(robustness_test nhms-sim nhms-ctrl nhms-run nhms-report nhms-spy nhms-sweep
  nhms-inner-loop)
