# Tests of the two ends of the LCM loop: the control node and the deadline clock (units) and the
# sim and controller nodes talking over memq:// (sharing loop_over_memq.h).
nhms_add_test(nodes_test
  SOURCES
    command_gate_test.cc
    control_node_test.cc
    control_responder_test.cc
    deadline_clock_test.cc
    lockstep_sim_test.cc
    peer_announcer_test.cc
    realtime_sim_test.cc
  LIBS nhms_nodes nhms_experiment nhms_test_support
  # The rogue answers within the sim's 5 ms lockstep timeout only when it gets its CPU on time.
  WALL_CLOCK "LoopOverMemq.AForeignControllerIsCountedAndNamedAndNeverObeyed")
