# cmake --install BUILD --prefix P (docs/interfaces.md "Build and install"): the programs in P/bin,
# the libraries in P/lib, the headers under P/include/nhms/, models, configs and the scripts the
# programs run under P/share/nhms/, and the CMake package nhms in P/lib/cmake/nhms.
include(CMakePackageConfigHelpers)

get_property(_nhms_libraries GLOBAL PROPERTY NHMS_EXPORTED_TARGETS)
get_property(_nhms_programs GLOBAL PROPERTY NHMS_PROGRAMS)
install(TARGETS ${_nhms_libraries} EXPORT nhmsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${_nhms_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Installed programs find their libraries (a shared build) beside them.
set_target_properties(${_nhms_programs} PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/nhms/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nhms
  FILES_MATCHING PATTERN "*.h")
get_target_property(_nhms_lcm_headers nhms_lcm_types NHMS_GENERATED_DIR)
install(DIRECTORY ${_nhms_lcm_headers}/nhms/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nhms
  FILES_MATCHING PATTERN "*.hpp")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/config
  DESTINATION ${NHMS_INSTALL_DATADIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_run.py ${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py
                 ${PROJECT_SOURCE_DIR}/scripts/sweep_dask.py
                 ${PROJECT_SOURCE_DIR}/scripts/plot_tune.py
  DESTINATION ${NHMS_INSTALL_DATADIR}/scripts)
if(TARGET nhms_lcm_types_java)
  install(FILES ${NHMS_LCM_TYPES_JAR} DESTINATION ${CMAKE_INSTALL_DATADIR}/java)
endif()

set(_nhms_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/nhms)
install(EXPORT nhmsTargets NAMESPACE nhms:: DESTINATION ${_nhms_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/nhmsConfig.cmake.in
  ${PROJECT_BINARY_DIR}/nhmsConfig.cmake
  INSTALL_DESTINATION ${_nhms_cmake_dir}
  PATH_VARS NHMS_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/nhmsConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/nhmsConfig.cmake ${PROJECT_BINARY_DIR}/nhmsConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/nhmsDependencies.cmake
  DESTINATION ${_nhms_cmake_dir})
