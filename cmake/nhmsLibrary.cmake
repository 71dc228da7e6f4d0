# nhms_export_library(TARGET NAME): one of the installed libraries, nhms::NAME both in this build
# (an alias) and for a consumer of the installed package (cmake/nhmsInstall.cmake).
function(nhms_export_library target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(nhms::${name} ALIAS ${target})
  set_property(GLOBAL APPEND PROPERTY NHMS_EXPORTED_TARGETS ${target})
endfunction()
