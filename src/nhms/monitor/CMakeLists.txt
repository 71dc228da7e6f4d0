# nhms_monitor: watching and reading back experiments: per-channel statistics and decoded fields
# for nhms-spy, LCM event logs read back into runs for nhms-report, a progress line for long runs.
add_library(nhms_monitor
  channel_statistics.cc
  log_traces.cc
  message_fields.cc
  count_progress.cc
  progress_line.cc
  spy_table.cc)
target_link_libraries(nhms_monitor PUBLIC nhms_core nhms_transport nhms_experiment)
