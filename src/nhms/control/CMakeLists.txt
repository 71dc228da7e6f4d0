# nhms_control: trajectory initialisation, scenarios, the controllers and their configs, the
# figures of merit. No plant, no transport.
add_library(nhms_control
  adaptive_pressure_loop.cc
  backstepping_controller.cc
  cascade_controller.cc
  config_section.cc
  config_overrides.cc
  controller_config.cc
  controller_registry.cc
  csv_scenario.cc
  feedforward_cascade_controller.cc
  figures_of_merit.cc
  full_backstepping_controller.cc
  load_mass_estimator.cc
  load_pressure_observer.cc
  pi_position_controller.cc
  pressure_loop_gain_estimator.cc
  pressure_pid.cc
  reference_source.cc
  scenario.cc
  trajectory.cc
  valve_flow_inverse.cc
  velocity_feedforward.cc)
target_link_libraries(nhms_control PUBLIC nhms_core Eigen3::Eigen yaml-cpp)
