# Tests of src/nhms/core: the programs' shared frame (diagnostics as values).
nhms_add_test(core_test SOURCES diagnostic_test.cc LIBS nhms_core nhms_test_support)
add_dependencies(core_test nhms-sim)
