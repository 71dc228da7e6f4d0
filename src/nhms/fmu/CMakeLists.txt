# nhms_fmu: an nhms plant as an FMI 2.0 co-simulation FMU (docs/fmu.md), on the plant library.
#   nhms_fmu_model   the variables, modelDescription.xml and one instance (FmuInstance)
#   nhms_fmu         that with the FMI 2.0 C functions, to link into a test or a benchmark
#   nhms_fmu_binary  the FMU's shared library, nhms_fmu.so, on libnhms_fmu_core.so.VERSION,
#                    with the shared libraries they need (MuJoCo's and MuJoCo's own) copied
#                    beside them and found by $ORIGIN, in <build>/<libdir>/nhms/fmu/linux64/,
#                    where nhms-fmu takes them from
#   nhms_fmu_package the ZIP archive and the packing of an FMU (nhms-fmu)
find_package(ZLIB REQUIRED)

add_library(nhms_fmu_model fmu_instance.cc fmu_variables.cc model_description.cc)
target_link_libraries(nhms_fmu_model PUBLIC nhms_plant)

add_library(nhms_fmu fmi2_functions.cc)
target_include_directories(nhms_fmu PUBLIC ${NHMS_FMI2_INCLUDE_DIR})
target_link_libraries(nhms_fmu PUBLIC nhms_fmu_model)

set(NHMS_FMU_BINARIES_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/nhms/fmu/linux64
    CACHE INTERNAL "where the build puts the FMU's binaries/linux64/")
# The core: the FMI functions prefixed nhms_fmu_, with the plant, under a soname of this version,
# so that one process shares it among all nhms FMUs of this version (fmi2_exports.cc). Never
# unloaded (-z nodelete): MuJoCo keeps a pointer to its callback for the process's life.
add_library(nhms_fmu_core SHARED fmi2_functions.cc)
target_compile_definitions(nhms_fmu_core PRIVATE NHMS_FMU_CORE)
target_include_directories(nhms_fmu_core PRIVATE ${NHMS_FMI2_INCLUDE_DIR})
target_link_libraries(nhms_fmu_core PRIVATE nhms_fmu_model)
target_link_options(nhms_fmu_core PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmi2_core_exports.map -Wl,--disable-new-dtags
  -Wl,-z,nodelete -Wl,-Bsymbolic)
set_target_properties(nhms_fmu_core PROPERTIES
  OUTPUT_NAME nhms_fmu_core VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION}
  LIBRARY_OUTPUT_DIRECTORY ${NHMS_FMU_BINARIES_DIR}
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN"
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fmi2_core_exports.map)
# The library an importer opens, named kFmuModelIdentifier (model_description.h): only the fmi2
# functions, passed on to the core; DT_RPATH $ORIGIN (not RUNPATH), so that the core's and
# MuJoCo's own dependencies are found beside it too.
add_library(nhms_fmu_binary MODULE fmi2_exports.cc)
target_include_directories(nhms_fmu_binary PRIVATE ${NHMS_FMI2_INCLUDE_DIR})
target_link_libraries(nhms_fmu_binary PRIVATE nhms_fmu_core)
target_link_options(nhms_fmu_binary PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmi2_exports.map -Wl,--disable-new-dtags
 )
set_target_properties(nhms_fmu_binary PROPERTIES
  OUTPUT_NAME nhms_fmu PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${NHMS_FMU_BINARIES_DIR}
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN"
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fmi2_exports.map)
add_custom_command(TARGET nhms_fmu_binary POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:nhms_fmu_binary>
          -P ${PROJECT_SOURCE_DIR}/cmake/CopyFmuDependencies.cmake
  COMMENT "Copying the FMU's shared libraries beside nhms_fmu.so")

add_library(nhms_fmu_package fmu_package.cc zip_archive.cc)
target_link_libraries(nhms_fmu_package PUBLIC nhms_fmu_model PRIVATE ZLIB::ZLIB)
target_compile_definitions(nhms_fmu_package PRIVATE NHMS_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
