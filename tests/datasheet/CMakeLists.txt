# nhms-model and the datasheet it reads (docs/identification.md, "The datasheet").
nhms_add_test(datasheet_model_test SOURCES datasheet_model_test.cc
  LIBS nhms_datasheet nhms_experiment nhms_test_support)
add_dependencies(datasheet_model_test nhms-model)
