# Tests of src/nhms/process: the child processes a program starts and owns, on /bin/sh and sleep.
nhms_add_test(process_test SOURCES child_process_test.cc LIBS nhms_process)
