#pragma once
// An untyped subscription for monitors (nhms-spy, loggers): every message on the channels that
// match a regex, as bytes, with its channel and time of receipt. messages.h tells the type.

#include <cstdint>
#include <functional>
#include <string>

#include "nhms/transport/subscription_base.h"
#include "nhms/transport/transport.h"

namespace nhms {

struct RawMessage {
  const std::string& channel;
  const std::uint8_t* data;    // valid during the handler call only
  int size;                    // bytes
  std::int64_t receive_utime;  // LCM's wall-clock timestamp at receipt, us
};

class RawSubscription final : public internal::SubscriptionBase {
 public:
  using Handler = std::function<void(const RawMessage&)>;

  // `channel_regex` as LCM takes it, anchored: ".*" is every channel, "NHMS_.*" one experiment.
  RawSubscription(Transport& transport, const std::string& channel_regex, Handler on_message);

  std::int64_t received_count() const { return received_count_; }

 private:
  void OnReceive(const std::string& channel, const std::uint8_t* data, int size,
                 std::int64_t receive_utime) override;

  Handler on_message_;
  std::int64_t received_count_ = 0;
};

}  // namespace nhms
