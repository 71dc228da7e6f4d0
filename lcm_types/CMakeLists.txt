# LCM message types of package nhms: C++ headers for the programs, a Java jar for lcm-spy, a Python
# package for controllers in Python (examples/python/).
set(NHMS_LCM_TYPE_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/sensor_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/command_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/controller_state_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/plant_state_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/sim_status_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/setpoint_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/setpoint_answer_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/reference_t.lcm)

# lcm-gen 1.5 copies each comment into a /** ... */ doc comment of the generated code: a "*/" or
# "/*" in a .lcm comment (e.g. "M*/A*") would end or nest it and break the build with that version.
foreach(type_file IN LISTS NHMS_LCM_TYPE_FILES)
  file(READ ${type_file} text)
  if(text MATCHES "\\*/|/\\*")
    message(FATAL_ERROR "${type_file}: '*/' or '/*' in a comment breaks lcm-gen 1.5's headers; "
                        "write e.g. 'M* / A*'")
  endif()
  # Every nhms type is signed (src/nhms/transport/message_authenticator.h): its last field is the
  # mac; a type without one would travel unsigned and be taken unchecked.
  string(REGEX REPLACE "//[^\n]*" "" code "${text}")
  if(NOT code MATCHES "byte[ \t]+mac\\[32\\][ \t]*;[ \t\r\n]*}[ \t\r\n]*$")
    message(FATAL_ERROR "${type_file}: an nhms type ends in 'byte mac[32];' (docs/interfaces.md, "
                        "authentication)")
  endif()
endforeach()

nhms_lcm_gen_cpp(TARGET nhms_lcm_types PACKAGE nhms TYPES ${NHMS_LCM_TYPE_FILES})
nhms_export_library(nhms_lcm_types lcm_types)

# The jar lands where scripts/lcm-spy looks for it: <build>/share/java/nhms_lcm_types.jar.
set(NHMS_LCM_TYPES_JAR ${CMAKE_BINARY_DIR}/share/java/nhms_lcm_types.jar CACHE INTERNAL "")
if(Java_FOUND AND LCM_JAR)
  nhms_lcm_gen_java(TARGET nhms_lcm_types_java PACKAGE nhms JAR ${NHMS_LCM_TYPES_JAR}
                    TYPES ${NHMS_LCM_TYPE_FILES})
else()
  message(WARNING "Java or /usr/share/java/lcm.jar not found: no nhms_lcm_types.jar, lcm-spy will "
                  "not decode the nhms types (install default-jdk-headless and liblcm-java)")
endif()

# The Python package lands in <build>/python/nhms/: PYTHONPATH=<build>/python makes `import nhms`.
# With NHMS_BUILD_PYTHON the types join the package of the bindings (python/nhms/).
set(NHMS_LCM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
set(_nhms_python_init "")
if(NHMS_BUILD_PYTHON)
  set(_nhms_python_init INIT ${PROJECT_SOURCE_DIR}/python/nhms/__init__.py)
endif()
nhms_lcm_gen_python(TARGET nhms_lcm_types_python PACKAGE nhms DIR ${NHMS_LCM_PYTHON_DIR}
                    ${_nhms_python_init} TYPES ${NHMS_LCM_TYPE_FILES})
