#pragma once
// What typed and raw subscriptions share: a native LCM subscription tied to one LcmTransport,
// removed when either side goes. Not for direct use: see subscription.h, raw_subscription.h.

#include <cstdint>
#include <string>

#include "nhms/transport/lcm_transport.h"

namespace lcm {
class Subscription;
struct ReceiveBuffer;
}  // namespace lcm

namespace nhms::internal {

class SubscriptionBase {
 public:
  SubscriptionBase(const SubscriptionBase&) = delete;
  SubscriptionBase& operator=(const SubscriptionBase&) = delete;

 protected:
  // `channel_regex` as LCM takes it (anchored); see ExactChannelRegex for one channel.
  SubscriptionBase(LcmTransport& transport, const std::string& channel_regex);
  virtual ~SubscriptionBase();

  // One received message. receive_utime: LCM's wall-clock timestamp at receipt, us.
  virtual void OnReceive(const std::string& channel, const std::uint8_t* data, int size,
                         std::int64_t receive_utime) = 0;

 private:
  friend class nhms::LcmTransport;
  static void Dispatch(const lcm::ReceiveBuffer* buffer, const std::string& channel,
                       SubscriptionBase* self);
  void Detach();  // the transport is going away

  LcmTransport* transport_;
  lcm::Subscription* native_ = nullptr;
};

// The LCM regex that matches exactly `channel` (LCM treats subscribe names as regexes).
std::string ExactChannelRegex(const std::string& channel);

}  // namespace nhms::internal
