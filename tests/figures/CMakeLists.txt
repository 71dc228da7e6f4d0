# Tests of the run summary on synthetic traces.
nhms_add_test(figures_test SOURCES run_summary_test.cc run_report_test.cc LIBS nhms_figures nhms_test_support)
