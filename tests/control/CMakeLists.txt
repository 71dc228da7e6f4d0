# tests of control
nhms_add_test(control_test
  SOURCES
    adaptive_pressure_loop_test.cc
    backstepping_controller_test.cc
    backstepping_law_test.cc
    config_overrides_test.cc
    controller_config_test.cc
    figures_of_merit_test.cc
    full_backstepping_controller_test.cc
    load_mass_estimator_test.cc
    load_pressure_observer_test.cc
    op_count_test.cc
    pi_position_controller_test.cc
    pressure_design_model.cc
    pressure_loop_gain_estimator_test.cc
    pressure_pid_test.cc
    scenario_test.cc
    trajectory_test.cc
    valve_flow_inverse_test.cc
  LIBS nhms_control nhms_test_support yaml-cpp)

# bs2's law is generated (scripts/generate_bs2_law.py, Debian's python3-sympy): regenerating it
# must give the file kept in the tree.
add_test(NAME bs2_law_generated
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/generate_bs2_law.py --check)
set_tests_properties(bs2_law_generated PROPERTIES TIMEOUT 300)

# The cascades at rest, closed loop on the real plant (issue 25).
nhms_add_test(rest_hold_test
  SOURCES rest_hold_test.cc
  LIBS nhms_experiment nhms_nodes nhms_test_support)
