# nhms_transport: a small message-bus interface (transport.h) over LCM or within one process, the
# nhms message types and the conversions from the signal structs of core (core/signals.h): no
# MuJoCo, no Eigen. The messages are signed and checked with OpenSSL's HMAC-SHA-256.
add_library(nhms_transport
  channel_filter.cc
  channel_names.cc
  drop_filter.cc
  event_log_reader.cc
  event_log_writer.cc
  in_process_transport.cc
  key_options.cc
  lcm_transport.cc
  lcm_url.cc
  message_authenticator.cc
  message_key.cc
  messages.cc
  multicast_route.cc
  raw_subscription.cc
  session_id.cc
  subscription_base.cc
  transport.cc
  udp_sockets.cc)
target_link_libraries(nhms_transport
  PUBLIC nhms_core nhms_lcm_types lcm::lcm
  PRIVATE OpenSSL::Crypto CLI11::CLI11)
