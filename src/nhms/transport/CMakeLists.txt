# nhms_transport: LCM behind a small interface (lcm_transport.h), the nhms message types and the
# conversions from the signal structs of core (core/signals.h): no MuJoCo, no Eigen.
add_library(nhms_transport
  channel_filter.cc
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
  subscription_base.cc
  udp_sockets.cc)
target_link_libraries(nhms_transport
  PUBLIC nhms_core nhms_lcm_types lcm::lcm)
