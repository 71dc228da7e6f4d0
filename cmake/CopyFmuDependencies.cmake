# cmake -DLIBRARY=<nhms_fmu.so> -P CopyFmuDependencies.cmake: copies every shared library LIBRARY
# needs, but the C and C++ runtimes every Linux machine has, beside it under its soname, so that
# the FMU loads where nhms and MuJoCo are not installed (docs/fmu.md, Limits).
get_filename_component(_dir ${LIBRARY} DIRECTORY)
file(GET_RUNTIME_DEPENDENCIES LIBRARIES ${LIBRARY}
  RESOLVED_DEPENDENCIES_VAR _resolved UNRESOLVED_DEPENDENCIES_VAR _unresolved
  POST_EXCLUDE_REGEXES "/ld-linux" "/libc\\.so" "/libm\\.so" "/libstdc\\+\\+\\.so" "/libgcc_s\\.so"
                       "/libpthread\\.so" "/libdl\\.so" "/librt\\.so" "/libmvec\\.so")
if(_unresolved)
  message(FATAL_ERROR "${LIBRARY}: unresolved shared libraries: ${_unresolved}")
endif()
foreach(_library IN LISTS _resolved)
  get_filename_component(_name ${_library} NAME)
  file(COPY_FILE ${_library} ${_dir}/${_name} ONLY_IF_DIFFERENT)
endforeach()
