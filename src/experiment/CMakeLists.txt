# nhms_experiment: experiments that drive a plant (and controllers) and record what happened.
add_library(nhms_experiment STATIC
  open_loop_experiment.cc
  voltage_schedule.cc
)
target_link_libraries(nhms_experiment PUBLIC nhms_core nhms_plant)
