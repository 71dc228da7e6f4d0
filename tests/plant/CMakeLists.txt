# Tests of the plant: MJCF model, plugins, numerics, and nhms-sim's handling of bad input.
nhms_add_test(plant_test
  SOURCES
    cylinders_test.cc
    gantry_test.cc
    hydraulic_actuator_test.cc
    lugre_friction_test.cc
    numerics_test.cc
    plant_overrides_test.cc
    plant_test_support.cc
    sensor_parameters_test.cc
    sim_input_test.cc
  LIBS nhms_plant nhms_experiment nhms_test_support)
# sim_input_test, cylinders_test and gantry_test run the real programs.
add_dependencies(plant_test nhms-sim nhms-run)
