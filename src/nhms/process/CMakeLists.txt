# nhms_process: child processes a program starts and owns (nhms-run's sim and controller).
add_library(nhms_process child_process.cc)
target_link_libraries(nhms_process PUBLIC nhms_core)
