# Debian's LCM 1.3.1 ships no CMake package: find the header, library and generator by path.
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLIB REQUIRED IMPORTED_TARGET glib-2.0)
add_library(lcm::lcm INTERFACE IMPORTED)
target_include_directories(lcm::lcm INTERFACE ${LCM_INCLUDE_DIR})
target_link_libraries(lcm::lcm INTERFACE ${LCM_LIBRARY} PkgConfig::GLIB)

# The Java side (types jar for lcm-spy) is optional at configure time.
find_file(LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
find_package(Java COMPONENTS Development)

# nhms_lcm_gen_cpp(TARGET <name> TYPES <file.lcm>...): an INTERFACE library whose include
# directory holds the lcm-gen C++ headers, regenerated whenever a .lcm file changes.
function(nhms_lcm_gen_cpp)
  cmake_parse_arguments(ARG "" "TARGET" "TYPES" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
  set(stamp ${out_dir}/lcm-gen.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${LCM_GEN} --cpp --cpp-hpath ${out_dir} ${ARG_TYPES}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${ARG_TYPES}
    COMMENT "lcm-gen --cpp"
    VERBATIM)
  add_custom_target(${ARG_TARGET}_gen DEPENDS ${stamp})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_gen)
  target_include_directories(${ARG_TARGET} INTERFACE ${out_dir})
  target_link_libraries(${ARG_TARGET} INTERFACE lcm::lcm)
endfunction()
