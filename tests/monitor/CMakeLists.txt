# Tests of nhms_monitor, nhms-run --log, nhms-report and nhms-spy.
nhms_add_test(monitor_test
  SOURCES channel_statistics_test.cc event_log_test.cc message_fields_test.cc progress_test.cc
  LIBS nhms_monitor nhms_nodes nhms_test_support util)
add_dependencies(monitor_test nhms-run)

# The real programs: nhms-run --log, nhms-report (in process, no network).
nhms_add_test(monitor_report_test
  SOURCES report_test.cc
  LIBS nhms_experiment nhms_monitor nhms_test_support nlohmann_json::nlohmann_json)
add_dependencies(monitor_report_test nhms-run nhms-report)

# nhms-spy over udpm (port 7660), fed by the test; the snapshot's rates hold only when the
# feeding thread gets its CPU on time.
nhms_add_test(monitor_spy_test SOURCES spy_test.cc LIBS nhms_transport nhms_test_support
  WALL_CLOCK "SpyTest.TheSnapshotListsEveryChannelWithItsRateTypeAndBadMessages")
add_dependencies(monitor_spy_test nhms-spy)

# Two-process runs over udpm (ports 7661-7663) with the stock lcm-logger and lcm-logplayer.
nhms_add_test(monitor_lcm_test SOURCES lcm_test.cc
  LIBS nhms_transport nhms_test_support nlohmann_json::nlohmann_json WALL_CLOCK "LcmMonitorTest.*")
# The stock tools of the LCM the build uses (cmake/LCM.cmake), never the first on PATH.
target_compile_definitions(monitor_lcm_test PRIVATE
  LCM_LOGGER_PROGRAM="${LCM_LOGGER}" LCM_LOGPLAYER_PROGRAM="${LCM_LOGPLAYER}")
add_dependencies(monitor_lcm_test nhms-run nhms-sim nhms-ctrl nhms-spy nhms-report)
