include(GoogleTest)

# nhms_add_test(NAME SOURCES... LIBS...): one gtest executable, its tests registered with ctest.
function(nhms_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" NHMS_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(support)
add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(transport)
add_subdirectory(experiment)
add_subdirectory(apps)
add_subdirectory(monitor)
add_subdirectory(robustness)
add_subdirectory(sweep)
