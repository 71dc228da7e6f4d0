# The architecture: core (errors, signals) <- plant, control, transport <- experiment <- analysis,
# apps.
add_library(nhms_core STATIC core/message_text.cc core/program.cc core/project_files.cc)
target_include_directories(nhms_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nhms_core PRIVATE CLI11::CLI11)
target_compile_definitions(nhms_core PRIVATE NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(transport)
add_subdirectory(nodes)
add_subdirectory(experiment)
add_subdirectory(monitor)
add_subdirectory(sweep)
add_subdirectory(analysis)
