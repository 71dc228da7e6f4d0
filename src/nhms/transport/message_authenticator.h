#pragma once
// Signs and checks the nhms messages (docs/interfaces.md, authentication): every nhms type ends
// in `byte mac[32]`, so an encoded message's last 32 bytes are its MAC, HMAC-SHA-256 under the
// rig's key (OpenSSL) of
//     channel name, one zero byte, the encoded message without its last 32 bytes
// (fingerprint included): a message moved to another channel or another type does not check. A
// controller in any language signs with its standard HMAC (examples/python/pi_controller.py).
// The Transport applies it to every type that carries a mac (transport.h, subscription.h):
// adding an authenticated type is its `byte mac[32];` line, last in the .lcm.

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>

#include "nhms/transport/message_key.h"

namespace nhms {

constexpr int kMacBytes = 32;

// An lcm-gen type carries a MAC when it has a member `mac` of 32 bytes (its last field).
template <class Msg, class = void>
struct CarriesMac : std::false_type {};
template <class Msg>
struct CarriesMac<Msg, std::void_t<decltype(std::declval<Msg&>().mac)>> : std::true_type {
  static_assert(std::is_same_v<decltype(std::declval<Msg&>().mac), std::uint8_t[kMacBytes]>,
                "an authenticated nhms type ends in `byte mac[32];`");
};
template <class Msg>
inline constexpr bool kCarriesMac = CarriesMac<Msg>::value;

class MessageAuthenticator {
 public:
  explicit MessageAuthenticator(const MessageKey& key);
  ~MessageAuthenticator();
  MessageAuthenticator(const MessageAuthenticator&) = delete;
  MessageAuthenticator& operator=(const MessageAuthenticator&) = delete;

  // Writes the MAC of the `size` bytes of an encoded message on `channel` into its last 32.
  void Sign(const std::string& channel, std::uint8_t* data, int size);
  // The encoded message's last 32 bytes are its MAC (compared in constant time); false for a
  // message shorter than a MAC.
  bool Verifies(const std::string& channel, const std::uint8_t* data, int size);

 private:
  void Compute(const std::string& channel, const std::uint8_t* data, int size,
               std::uint8_t (&mac)[kMacBytes]);

  struct OpenSsl;  // OpenSSL's MAC and its context, kept for every message
  OpenSsl* openssl_;
};

}  // namespace nhms
