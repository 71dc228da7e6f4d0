# nhms_transport: LCM behind a small interface (lcm_transport.h), the nhms message types and the
# conversions from the plant's and controller's structs. Includes plant/plant.h and
# control/controller.h for their structs only; links neither nhms_plant nor nhms_control.
add_library(nhms_transport STATIC
  channel_names.cc
  drop_filter.cc
  event_log_reader.cc
  event_log_writer.cc
  lcm_transport.cc
  lcm_url.cc
  messages.cc
  multicast_route.cc
  raw_subscription.cc
  session_id.cc
  subscription_base.cc)
target_link_libraries(nhms_transport
  PUBLIC nhms_core nhms_lcm_types lcm::lcm
  PRIVATE Eigen3::Eigen)
target_include_directories(nhms_transport PRIVATE
  $<TARGET_PROPERTY:mujoco::mujoco,INTERFACE_INCLUDE_DIRECTORIES>)
