# Tests of the LCM message types, the transport layer and the lcm-spy launcher.
nhms_add_test(transport_messages_test SOURCES messages_test.cc message_field_lists_test.cc
  LIBS nhms_transport nhms_test_support Eigen3::Eigen)
# The conversions test builds PlantState and ControllerState: their headers only, no nhms_plant.
target_include_directories(transport_messages_test PRIVATE
  $<TARGET_PROPERTY:mujoco::mujoco,INTERFACE_INCLUDE_DIRECTORIES>)

nhms_add_test(transport_test
  SOURCES channel_names_test.cc drop_filter_test.cc lcm_url_test.cc message_authentication_test.cc
  subscription_test.cc
  LIBS nhms_transport nhms_test_support OpenSSL::Crypto)

nhms_add_test(transport_udpm_test SOURCES udpm_test.cc channel_filter_test.cc
  LIBS nhms_transport nhms_test_support)

if(TARGET nhms_lcm_types_java)
  nhms_add_test(transport_lcm_spy_test SOURCES lcm_spy_test.cc LIBS nhms_transport)
  add_dependencies(transport_lcm_spy_test nhms_lcm_types_java)
  target_compile_definitions(transport_lcm_spy_test PRIVATE
    NHMS_TYPES_JAR="${NHMS_LCM_TYPES_JAR}" LCM_JAR="${LCM_JAR}"
    JAVA_EXECUTABLE="${Java_JAVA_EXECUTABLE}")
endif()
