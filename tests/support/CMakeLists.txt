# What the tests share: the real programs run in the background or to their end (a realtime rig at
# SCHED_FIFO where granted, setpoints typed from a shell), the loopback route every udpm test
# checks first, a test's temporary files, model text, LCM messages as bytes and the .lcm files.
add_library(nhms_test_support STATIC
  background_program.cc lcm_fields.cc loopback_route.cc model_text.cc one_line_error.cc
  read_file.cc rig_priority.cc shell_setpoints.cc temp_dir.cc)
target_include_directories(nhms_test_support PUBLIC ${CMAKE_SOURCE_DIR}/tests)
# ExitStatus comes from experiment/child_process.h, header only: a test that calls its Describe()
# links nhms_experiment itself, and the transport tests stay free of the plant.
target_link_libraries(nhms_test_support PUBLIC nhms_core GTest::gtest)
target_compile_definitions(nhms_test_support PRIVATE
  NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" NHMS_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
