# One executable per program of docs/interfaces.md; all land in build/bin/ and are installed to
# <prefix>/bin. Default files (models/, config/, scripts/) are found through core/project_files.h.
function(nhms_add_app name)
  add_executable(${name} ${ARGN})
  set_property(GLOBAL APPEND PROPERTY NHMS_PROGRAMS ${name})
endfunction()

nhms_add_app(nhms-sim nhms_sim.cc)
target_link_libraries(nhms-sim PRIVATE nhms_experiment nhms_nodes CLI11::CLI11)

nhms_add_app(nhms-ctrl nhms_ctrl.cc)
target_link_libraries(nhms-ctrl PRIVATE nhms_nodes CLI11::CLI11)

nhms_add_app(nhms-setpoint nhms_setpoint.cc)
target_link_libraries(nhms-setpoint PRIVATE nhms_transport CLI11::CLI11)

nhms_add_app(nhms-run nhms_run.cc)
target_link_libraries(nhms-run PRIVATE nhms_experiment nhms_excitation nhms_figures nhms_monitor
  CLI11::CLI11)

nhms_add_app(nhms-spy nhms_spy.cc)
target_link_libraries(nhms-spy PRIVATE nhms_monitor CLI11::CLI11)

nhms_add_app(nhms-report nhms_report.cc)
target_link_libraries(nhms-report PRIVATE nhms_monitor nhms_figures CLI11::CLI11)

nhms_add_app(nhms-sweep nhms_sweep.cc)
target_link_libraries(nhms-sweep PRIVATE nhms_sweep nhms_monitor CLI11::CLI11)

nhms_add_app(nhms-inner-loop nhms_inner_loop.cc)
target_link_libraries(nhms-inner-loop PRIVATE nhms_analysis CLI11::CLI11)

if(TARGET nhms_fmu_package)
  nhms_add_app(nhms-fmu nhms_fmu.cc)
  target_link_libraries(nhms-fmu PRIVATE nhms_fmu_package CLI11::CLI11)
  add_dependencies(nhms-fmu nhms_fmu_binary)  # the FMU's library, packed from the build tree
  # The shipped model's FMU, <build>/fmu/nhms.fmu, installed as <prefix>/share/nhms/fmu/nhms.fmu;
  # nhms-fmu is installed with the FMU's binaries to pack any other model.
  set(_nhms_fmu ${CMAKE_BINARY_DIR}/fmu/nhms.fmu)
  add_custom_command(OUTPUT ${_nhms_fmu}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/fmu
    COMMAND nhms-fmu ${PROJECT_SOURCE_DIR}/models/nhms.xml ${_nhms_fmu}
    DEPENDS nhms-fmu nhms_fmu_binary ${PROJECT_SOURCE_DIR}/models/nhms.xml
    COMMENT "Packing models/nhms.xml as fmu/nhms.fmu")
  add_custom_target(nhms_fmu_shipped ALL DEPENDS ${_nhms_fmu})
  install(FILES ${_nhms_fmu} DESTINATION ${NHMS_INSTALL_DATADIR}/fmu)
  install(DIRECTORY ${NHMS_FMU_BINARIES_DIR}/
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/nhms/fmu/linux64 USE_SOURCE_PERMISSIONS)
endif()

nhms_add_app(nhms-model nhms_model.cc)
target_link_libraries(nhms-model PRIVATE nhms_datasheet CLI11::CLI11)

nhms_add_app(nhms-excite nhms_excite.cc)
target_link_libraries(nhms-excite PRIVATE nhms_excitation CLI11::CLI11)

# The plots of nhms-identify --report: a python3 with matplotlib (scripts/setup installs Debian's),
# found here once; none found, --report writes the tables and says the plots are missing.
find_program(NHMS_PLOT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NHMS_PLOT_PYTHON)
  execute_process(COMMAND ${NHMS_PLOT_PYTHON} -c "import matplotlib"
    RESULT_VARIABLE nhms_matplotlib_missing OUTPUT_QUIET ERROR_QUIET)
  if(nhms_matplotlib_missing)
    set(NHMS_PLOT_PYTHON "")
  endif()
endif()
nhms_add_app(nhms-identify nhms_identify.cc)
target_link_libraries(nhms-identify PRIVATE nhms_identification CLI11::CLI11)
target_compile_definitions(nhms-identify PRIVATE NHMS_PLOT_PYTHON="${NHMS_PLOT_PYTHON}")

# nhms-tune (docs/control.md "Robust tuning: nhms-tune"): a Python program, CMA-ES from the cma
# package, in the project's venv (scripts/setup), its plot by NHMS_PLOT_PYTHON; each evaluation is
# an nhms-sweep beside it. Without a venv that imports cma and yaml it is not built (and its test
# not registered): scripts/setup makes one.
nhms_venv_python_with(NHMS_TUNE_PYTHON cma yaml numpy)
if(NHMS_TUNE_PYTHON)
  set(NHMS_TUNE_PYTHON ${NHMS_TUNE_PYTHON} PARENT_SCOPE)
  configure_file(nhms_tune.py ${CMAKE_BINARY_DIR}/bin/nhms-tune @ONLY
                 FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                  WORLD_READ WORLD_EXECUTE)
  install(PROGRAMS ${CMAKE_BINARY_DIR}/bin/nhms-tune DESTINATION ${CMAKE_INSTALL_BINDIR})
else()
  message(WARNING "no ${PROJECT_SOURCE_DIR}/.venv whose python3 imports cma and yaml: nhms-tune "
                  "is not built (scripts/setup makes it)")
endif()
