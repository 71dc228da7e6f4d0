# The architecture, one room per folder under src/nhms/ (headers included as "nhms/<room>/x.h"):
#   core (errors, signals, programs) <- plant, control, transport, process
#   <- nodes (the two ends of the loop) <- experiment (the loops) <- figures, monitor, sweep,
#   analysis (the inner loop linearised) <- apps; fmu (the plant as an FMU) on plant alone;
#   datasheet (a model from a rig's figures) on core; excitation (signals for identification)
#   on experiment; identification (parameters fitted to a record) on plant and monitor, not
#   exported (it needs Ceres).
add_library(nhms_core
  nhms/core/decimal_number.cc
  nhms/core/diagnostic.cc
  nhms/core/excerpt.cc
  nhms/core/input_file.cc
  nhms/core/line_budget.cc
  nhms/core/message_text.cc
  nhms/core/output_file.cc
  nhms/core/program.cc
  nhms/core/project_files.cc
  nhms/core/stop_signal.cc
  nhms/core/whole_steps.cc)
target_include_directories(nhms_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nhms_core PRIVATE CLI11::CLI11 Threads::Threads)
# Where the programs find models/, config/, scripts/ (core/project_files.h): beside an installed
# program, else in this source tree (nhms's, also under another project's add_subdirectory).
target_compile_definitions(nhms_core PRIVATE NHMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NHMS_INSTALL_DATADIR="${NHMS_INSTALL_DATADIR}")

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
if(NHMS_FMI2_INCLUDE_DIR)
  add_subdirectory(nhms/fmu)  # the plant as an FMU (docs/fmu.md); its library is not exported
endif()
add_subdirectory(nhms/datasheet)
add_subdirectory(nhms/excitation)
add_subdirectory(nhms/identification)

foreach(room IN ITEMS core plant control transport process nodes experiment figures monitor sweep
                      analysis datasheet excitation)
  nhms_export_library(nhms_${room} ${room})
endforeach()
