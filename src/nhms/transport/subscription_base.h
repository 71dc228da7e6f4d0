#pragma once
// What typed and raw subscriptions share: a subscription tied to one Transport, removed when
// either side goes. Not for direct use: see subscription.h, raw_subscription.h.

#include <cstdint>
#include <string>

#include "nhms/transport/transport.h"

namespace nhms::internal {

class SubscriptionBase {
 public:
  SubscriptionBase(const SubscriptionBase&) = delete;
  SubscriptionBase& operator=(const SubscriptionBase&) = delete;

 protected:
  // `channel_regex` as LCM takes it (anchored); see ExactChannelRegex for one channel.
  // exact_channel: the one channel the regex matches, "" when it may match several.
  SubscriptionBase(Transport& transport, const std::string& channel_regex,
                   std::string exact_channel = "");
  virtual ~SubscriptionBase();

  // One received message. receive_utime: the wall-clock timestamp at receipt, us.
  virtual void OnReceive(const std::string& channel, const std::uint8_t* data, int size,
                         std::int64_t receive_utime) = 0;

  // The received message carries the MAC of the transport's key, or the transport has none.
  bool Authentic(const std::string& channel, const std::uint8_t* data, int size) const;

 private:
  friend class nhms::Transport;
  void Detach() { transport_ = nullptr; }  // the transport is going away

  Transport* transport_;
  std::string exact_channel_;
};

// The LCM regex that matches exactly `channel` (LCM treats subscribe names as regexes).
std::string ExactChannelRegex(const std::string& channel);

}  // namespace nhms::internal
