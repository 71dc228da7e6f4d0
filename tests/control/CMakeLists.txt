# tests of control
nhms_add_test(control_test
  SOURCES
    backstepping_controller_test.cc
    control_node_test.cc
    controller_config_test.cc
    figures_of_merit_test.cc
    pi_position_controller_test.cc
    pressure_pid_test.cc
    scenario_test.cc
    trajectory_test.cc
  LIBS nhms_control nhms_test_support yaml-cpp)
