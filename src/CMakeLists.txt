# The architecture, one room per folder under src/nhms/ (headers included as "nhms/<room>/x.h"):
#   core (errors, signals, programs) <- plant, control, transport, process
#   <- nodes (the two ends of the loop) <- experiment (the loops) <- figures, monitor, sweep,
#   analysis (the inner loop linearised) <- apps.
add_library(nhms_core STATIC
  nhms/core/message_text.cc
  nhms/core/program.cc
  nhms/core/project_files.cc
  nhms/core/stop_signal.cc)
target_include_directories(nhms_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nhms_core PRIVATE CLI11::CLI11 Threads::Threads)
target_compile_definitions(nhms_core PRIVATE NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_subdirectory(nhms/plant)
add_subdirectory(nhms/control)
add_subdirectory(nhms/transport)
add_subdirectory(nhms/process)
add_subdirectory(nhms/nodes)
add_subdirectory(nhms/experiment)
add_subdirectory(nhms/figures)
add_subdirectory(nhms/monitor)
add_subdirectory(nhms/sweep)
add_subdirectory(nhms/analysis)
