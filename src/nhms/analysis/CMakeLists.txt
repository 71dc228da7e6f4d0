# nhms_analysis: the pressure loop linearised about operating points of the paper run, sampled
# with the hold, its frequency responses and margins (README "Inner-loop analysis").
add_library(nhms_analysis
  discrete_pid_model.cc
  loop_margins.cc
  paper_operating_points.cc
  pressure_loop_model.cc
  pressure_operating_point.cc
  pressure_plant_linearisation.cc
  step_figures.cc
  valve_inverse_feedforward.cc
  zero_order_hold.cc)
target_link_libraries(nhms_analysis PUBLIC nhms_experiment nhms_plant nhms_control Eigen3::Eigen)
