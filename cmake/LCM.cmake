# LCM's generator and tools, found beside the library that cmake/nhmsDependencies.cmake found
# (LCM_LIBRARY, the lcm::lcm target), and the functions that run lcm-gen.

# The tools come from the LCM installation the library belongs to, never from whatever is first on
# PATH: another LCM's lcm-gen writes other headers (1.5 puts the .lcm comments into doc comments),
# another lcm-logger a differently queued recording. The library is <prefix>/lib/liblcm.so or
# <prefix>/lib/<multiarch>/liblcm.so; a user with the tools elsewhere sets LCM_GEN etc. by hand.
get_filename_component(_lcm_lib_dir "${LCM_LIBRARY}" REALPATH)
get_filename_component(_lcm_lib_dir "${_lcm_lib_dir}" DIRECTORY)
get_filename_component(_lcm_prefix_1 "${_lcm_lib_dir}/.." ABSOLUTE)
get_filename_component(_lcm_prefix_2 "${_lcm_lib_dir}/../.." ABSOLUTE)
set(LCM_TOOL_DIRS "${_lcm_prefix_1}/bin" "${_lcm_prefix_2}/bin")
foreach(_tool IN ITEMS gen logger logplayer)
  string(TOUPPER "${_tool}" _var)
  find_program(LCM_${_var} lcm-${_tool} PATHS ${LCM_TOOL_DIRS} NO_DEFAULT_PATH REQUIRED
               DOC "lcm-${_tool} of the LCM installation beside ${LCM_LIBRARY}")
endforeach()
message(STATUS "LCM tools: ${LCM_GEN}, ${LCM_LOGGER}, ${LCM_LOGPLAYER}")

# The Java side (types jar for lcm-spy) is optional at configure time.
find_file(LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
find_package(Java COMPONENTS Development)

# The generators below expect one struct per .lcm file, named like the file (sensor_t.lcm holds
# struct sensor_t), so the generated file names are known at configure time and Ninja sees them.

# lcm-gen 1.3.1's C++ string decode trusts a negative length: patched after generation.
set(NHMS_LCM_STRING_CHECK ${CMAKE_CURRENT_LIST_DIR}/LcmGenStringCheck.cmake)

# nhms_lcm_gen_cpp(TARGET <name> PACKAGE <pkg> TYPES <file.lcm>...): an INTERFACE library whose
# include directory holds the lcm-gen C++ headers (#include "<pkg>/<type>.hpp"), regenerated
# whenever a .lcm file changes.
function(nhms_lcm_gen_cpp)
  cmake_parse_arguments(ARG "" "TARGET;PACKAGE" "TYPES" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
  set(types "")
  set(headers "")
  foreach(type_file IN LISTS ARG_TYPES)
    get_filename_component(type_file ${type_file} ABSOLUTE)
    get_filename_component(type_name ${type_file} NAME_WE)
    list(APPEND types ${type_file})
    list(APPEND headers ${out_dir}/${ARG_PACKAGE}/${type_name}.hpp)
  endforeach()
  add_custom_command(
    OUTPUT ${headers}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${out_dir} ${types}
    COMMAND ${CMAKE_COMMAND} "-DHEADERS=${headers}" -P ${NHMS_LCM_STRING_CHECK}
    DEPENDS ${types} ${NHMS_LCM_STRING_CHECK}
    COMMENT "lcm-gen --cpp: ${ARG_TARGET}"
    VERBATIM)
  add_custom_target(${ARG_TARGET}_gen DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_gen)
  target_include_directories(${ARG_TARGET} INTERFACE
    $<BUILD_INTERFACE:${out_dir}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${ARG_TARGET} PROPERTIES NHMS_GENERATED_DIR ${out_dir})
  target_link_libraries(${ARG_TARGET} INTERFACE lcm::lcm)
  # LCM 1.3.1's lcm_coretypes.h decodes a double by writing it through an int64_t pointer: under
  # strict aliasing, GCC 12 -O3 may read a decoded double as the value it had before the decode
  # (a zero-initialised plant_state_t decoded inline came out all zeros, seq and utime right).
  # Every user of the headers, inside the build and outside it, compiles without that assumption.
  target_compile_options(${ARG_TARGET} INTERFACE
    $<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>>:-fno-strict-aliasing>)
endfunction()

# nhms_lcm_gen_java(TARGET <name> PACKAGE <pkg> JAR <path.jar> TYPES <file.lcm>...): a target in
# ALL that generates the Java classes, compiles them against Debian's lcm.jar and packs JAR, for
# the stock lcm-spy to decode the types. Needs LCM_JAR and Java_FOUND.
function(nhms_lcm_gen_java)
  cmake_parse_arguments(ARG "" "TARGET;PACKAGE;JAR" "TYPES" ${ARGN})
  set(src_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(class_dir ${CMAKE_CURRENT_BINARY_DIR}/java-classes)
  set(types "")
  set(sources "")
  foreach(type_file IN LISTS ARG_TYPES)
    get_filename_component(type_file ${type_file} ABSOLUTE)
    get_filename_component(type_name ${type_file} NAME_WE)
    list(APPEND types ${type_file})
    list(APPEND sources ${src_dir}/${ARG_PACKAGE}/${type_name}.java)
  endforeach()
  get_filename_component(jar_dir ${ARG_JAR} DIRECTORY)
  add_custom_command(
    OUTPUT ${sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${src_dir}
    COMMAND ${LCM_GEN} --java --jpath ${src_dir} ${types}
    DEPENDS ${types}
    COMMENT "lcm-gen --java: ${ARG_TARGET}"
    VERBATIM)
  # A fresh class directory each time, so a type removed from TYPES leaves no class behind.
  add_custom_command(
    OUTPUT ${ARG_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${class_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${class_dir} ${jar_dir}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -cp ${LCM_JAR} -d ${class_dir} ${sources}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${ARG_JAR} -C ${class_dir} .
    DEPENDS ${sources} ${LCM_JAR}
    COMMENT "javac + jar: ${ARG_JAR}"
    VERBATIM)
  add_custom_target(${ARG_TARGET} ALL DEPENDS ${ARG_JAR})
endfunction()

# nhms_lcm_gen_python(TARGET <name> PACKAGE <pkg> DIR <dir> [INIT <file>] TYPES <file.lcm>...): a
# target in ALL that writes the lcm-gen Python classes into DIR/<pkg>/ (with its __init__.py), for
# controllers in Python: PYTHONPATH=DIR, then `from <pkg> import sensor_t`. INIT: the package's own
# __init__.py, which lcm-gen appends its imports to (the Python package nhms, python/).
function(nhms_lcm_gen_python)
  cmake_parse_arguments(ARG "" "TARGET;PACKAGE;DIR;INIT" "TYPES" ${ARGN})
  set(types "")
  set(init ${ARG_DIR}/${ARG_PACKAGE}/__init__.py)
  set(sources ${init})
  foreach(type_file IN LISTS ARG_TYPES)
    get_filename_component(type_file ${type_file} ABSOLUTE)
    get_filename_component(type_name ${type_file} NAME_WE)
    list(APPEND types ${type_file})
    list(APPEND sources ${ARG_DIR}/${ARG_PACKAGE}/${type_name}.py)
  endforeach()
  set(start_init "")
  if(ARG_INIT)
    set(start_init COMMAND ${CMAKE_COMMAND} -E copy ${ARG_INIT} ${init})
  endif()
  # A fresh __init__.py each time: lcm-gen adds to an existing one, never removes from it. The
  # rest of the folder stays (the Python package's other files live there too).
  add_custom_command(
    OUTPUT ${sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_DIR}/${ARG_PACKAGE}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${sources}
    ${start_init}
    COMMAND ${LCM_GEN} --python --ppath ${ARG_DIR} ${types}
    DEPENDS ${types} ${ARG_INIT}
    COMMENT "lcm-gen --python: ${ARG_TARGET}"
    VERBATIM)
  add_custom_target(${ARG_TARGET} ALL DEPENDS ${sources})
endfunction()
