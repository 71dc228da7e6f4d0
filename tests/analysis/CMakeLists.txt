# Tests of the pressure-loop analysis: the discretisation, the PID's model, the Jacobians, the
# margins on closed forms, and the linear loop against the plant in MuJoCo.
nhms_add_test(analysis_test
  SOURCES
    discrete_pid_model_test.cc
    loop_margins_test.cc
    pressure_loop_step_test.cc
    pressure_plant_linearisation_test.cc
    zero_order_hold_test.cc
  LIBS nhms_analysis)
