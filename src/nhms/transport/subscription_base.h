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
  // exact_channel: the one channel the regex matches, "" when it may match several.
  SubscriptionBase(LcmTransport& transport, const std::string& channel_regex,
                   std::string exact_channel = "");
  virtual ~SubscriptionBase();

  // One received message. receive_utime: LCM's wall-clock timestamp at receipt, us.
  virtual void OnReceive(const std::string& channel, const std::uint8_t* data, int size,
                         std::int64_t receive_utime) = 0;

 private:
  friend class nhms::LcmTransport;
  const std::string& exact_channel() const { return exact_channel_; }
  static void Dispatch(const lcm::ReceiveBuffer* buffer, const std::string& channel,
                       SubscriptionBase* self);
  void Detach();      // the transport is going away
  void Unregister();  // from the transport's list and its channel filter

  LcmTransport* transport_;
  std::string exact_channel_;
  lcm::Subscription* native_ = nullptr;
};

// The LCM regex that matches exactly `channel` (LCM treats subscribe names as regexes).
std::string ExactChannelRegex(const std::string& channel);

}  // namespace nhms::internal
