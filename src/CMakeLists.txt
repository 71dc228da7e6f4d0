# The architecture: core (errors, signals) <- plant, control, transport <- experiment <- apps.
add_library(nhms_core INTERFACE)
target_include_directories(nhms_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(transport)
add_subdirectory(experiment)
