# LCM message types of package nhms: C++ headers for the programs, a Java jar for lcm-spy.
set(NHMS_LCM_TYPE_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/sensor_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/command_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/controller_state_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/plant_state_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/sim_status_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/setpoint_t.lcm)

nhms_lcm_gen_cpp(TARGET nhms_lcm_types PACKAGE nhms TYPES ${NHMS_LCM_TYPE_FILES})

# The jar lands where scripts/lcm-spy looks for it: <build>/share/java/nhms_lcm_types.jar.
set(NHMS_LCM_TYPES_JAR ${CMAKE_BINARY_DIR}/share/java/nhms_lcm_types.jar CACHE INTERNAL "")
if(Java_FOUND AND LCM_JAR)
  nhms_lcm_gen_java(TARGET nhms_lcm_types_java PACKAGE nhms JAR ${NHMS_LCM_TYPES_JAR}
                    TYPES ${NHMS_LCM_TYPE_FILES})
else()
  message(WARNING "Java or /usr/share/java/lcm.jar not found: no nhms_lcm_types.jar, lcm-spy will "
                  "not decode the nhms types (install default-jdk-headless and liblcm-java)")
endif()
