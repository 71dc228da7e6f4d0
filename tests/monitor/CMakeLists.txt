# Tests of nhms_monitor, nhms-run --log, nhms-report and nhms-spy.
nhms_add_test(monitor_test
  SOURCES channel_statistics_test.cc event_log_test.cc message_fields_test.cc
  LIBS nhms_monitor)
