# tests of control
nhms_add_test(control_test
  SOURCES
    backstepping_controller_test.cc
    backstepping_law_test.cc
    controller_config_test.cc
    figures_of_merit_test.cc
    full_backstepping_controller_test.cc
    op_count_test.cc
    pi_position_controller_test.cc
    pressure_loop_gain_estimator_test.cc
    pressure_pid_test.cc
    scenario_test.cc
    trajectory_test.cc
  LIBS nhms_control nhms_test_support yaml-cpp)

# bs2's law is generated (scripts/generate_bs2_law.py, Debian's python3-sympy): regenerating it
# must give the file kept in the tree.
add_test(NAME bs2_law_generated
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/generate_bs2_law.py --check)
set_tests_properties(bs2_law_generated PROPERTIES TIMEOUT 300)
