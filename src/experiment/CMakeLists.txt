# nhms_experiment: experiments that drive a plant (and controllers) and record what happened.
add_library(nhms_experiment STATIC
  child_process.cc
  closed_loop.cc
  closed_loop_recorder.cc
  command_line.cc
  event_log_writer.cc
  figures.cc
  lcm_experiment.cc
  open_loop_experiment.cc
  output_paths.cc
  run_limits.cc
  run_report.cc
  run_summary.cc
  trace_assembler.cc
  trace_csv.cc
  voltage_schedule.cc
)
target_link_libraries(nhms_experiment PUBLIC nhms_core nhms_plant nhms_control nhms_transport nhms_nodes nlohmann_json::nlohmann_json)
