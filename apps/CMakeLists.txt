# One executable per program of docs/interfaces.md; all land in build/bin/ and are installed to
# <prefix>/bin. Default files (models/, config/, scripts/) are found through core/project_files.h.
function(nhms_add_app name)
  add_executable(${name} ${ARGN})
  set_property(GLOBAL APPEND PROPERTY NHMS_PROGRAMS ${name})
endfunction()

nhms_add_app(nhms-sim nhms_sim.cc)
target_link_libraries(nhms-sim PRIVATE nhms_experiment nhms_figures nhms_nodes CLI11::CLI11)

nhms_add_app(nhms-ctrl nhms_ctrl.cc)
target_link_libraries(nhms-ctrl PRIVATE nhms_nodes CLI11::CLI11)

nhms_add_app(nhms-setpoint nhms_setpoint.cc)
target_link_libraries(nhms-setpoint PRIVATE nhms_transport CLI11::CLI11)

nhms_add_app(nhms-run nhms_run.cc)
target_link_libraries(nhms-run PRIVATE nhms_experiment nhms_figures nhms_monitor CLI11::CLI11)

nhms_add_app(nhms-spy nhms_spy.cc)
target_link_libraries(nhms-spy PRIVATE nhms_monitor nhms_nodes CLI11::CLI11)

nhms_add_app(nhms-report nhms_report.cc)
target_link_libraries(nhms-report PRIVATE nhms_monitor CLI11::CLI11)

nhms_add_app(nhms-sweep nhms_sweep.cc)
target_link_libraries(nhms-sweep PRIVATE nhms_sweep CLI11::CLI11)

nhms_add_app(nhms-inner-loop nhms_inner_loop.cc)
target_link_libraries(nhms-inner-loop PRIVATE nhms_analysis CLI11::CLI11)
