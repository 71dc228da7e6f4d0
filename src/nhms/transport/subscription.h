#pragma once
// A typed subscription to one channel in the manner of Drake's lcm::Subscriber: it keeps the
// latest message that decoded, how many did, and whether one arrived since the last TakeNew().
// Bytes that do not decode as Msg (truncated, trailing bytes, another type's fingerprint) are
// counted and otherwise ignored: they never replace the latest message. So is, on an
// authenticated transport (transport.h), a message of a type with a mac that does not check: it
// goes, as what it claims, to the OnUnauthenticated handler only (to name its sender).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "nhms/transport/decode_exactly.h"
#include "nhms/transport/subscription_base.h"
#include "nhms/transport/transport.h"

namespace nhms {

template <class Msg>
class Subscription final : public internal::SubscriptionBase {
 public:
  // Called for every message that decodes, after latest() has been updated.
  using Handler = std::function<void(const Msg&)>;
  // Called for every message that decodes but fails the MAC check: what it claims to be.
  using UnauthenticatedHandler = std::function<void(const std::string& channel, const Msg&)>;

  Subscription(Transport& transport, const std::string& channel, Handler on_message = {})
      : SubscriptionBase(transport, internal::ExactChannelRegex(channel), channel),
        on_message_(std::move(on_message)) {}

  void OnUnauthenticated(UnauthenticatedHandler handler) {
    on_unauthenticated_ = std::move(handler);
  }

  bool has_message() const { return received_count_ > 0; }
  const Msg& latest() const { return latest_; }  // value-initialised before the first message
  std::int64_t latest_receive_utime() const { return latest_receive_utime_; }  // wall clock, us

  bool has_new() const { return has_new_; }
  // The latest message if it arrived since the last call, else nothing.
  std::optional<Msg> TakeNew() {
    if (!has_new_) return std::nullopt;
    has_new_ = false;
    return latest_;
  }

  std::int64_t received_count() const { return received_count_; }
  std::int64_t undecodable_count() const { return undecodable_count_; }
  // Decoded, but the MAC does not check: never taken.
  std::int64_t unauthenticated_count() const { return unauthenticated_count_; }

 private:
  void OnReceive(const std::string& channel, const std::uint8_t* data, int size,
                 std::int64_t receive_utime) override {
    Msg message{};
    if (!DecodeExactly(message, data, size)) {
      ++undecodable_count_;
      return;
    }
    if constexpr (kCarriesMac<Msg>) {
      if (!Authentic(channel, data, size)) {
        ++unauthenticated_count_;
        if (on_unauthenticated_) on_unauthenticated_(channel, message);
        return;
      }
    }
    latest_ = std::move(message);
    latest_receive_utime_ = receive_utime;
    has_new_ = true;
    ++received_count_;
    if (on_message_) on_message_(latest_);
  }

  Handler on_message_;
  UnauthenticatedHandler on_unauthenticated_;
  Msg latest_{};
  std::int64_t latest_receive_utime_ = 0;
  bool has_new_ = false;
  std::int64_t received_count_ = 0;
  std::int64_t undecodable_count_ = 0;
  std::int64_t unauthenticated_count_ = 0;
};

}  // namespace nhms
