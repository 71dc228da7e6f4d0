# Tests of the two ends of the LCM loop: the control node (unit) and the sim and controller nodes
# talking over memq://.
nhms_add_test(nodes_test SOURCES control_node_test.cc nodes_test.cc
  LIBS nhms_nodes nhms_experiment nhms_test_support)
