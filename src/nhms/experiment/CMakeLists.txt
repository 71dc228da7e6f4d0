# nhms_experiment: the loops that drive a plant (and controllers) and record what happened: in
# process, over LCM with child processes, open loop from a voltage schedule.
add_library(nhms_experiment
  closed_loop.cc
  command_line.cc
  lcm_experiment.cc
  open_loop_experiment.cc
  run_limits.cc
  simulated_time_log.cc
  trace_assembler.cc
  voltage_schedule.cc
)
target_link_libraries(nhms_experiment PUBLIC nhms_core nhms_plant nhms_control nhms_transport
  nhms_nodes nhms_process)
