#include "nhms/transport/raw_subscription.h"

#include <utility>

namespace nhms {

RawSubscription::RawSubscription(Transport& transport, const std::string& channel_regex,
                                 Handler on_message)
    : SubscriptionBase(transport, channel_regex), on_message_(std::move(on_message)) {}

void RawSubscription::OnReceive(const std::string& channel, const std::uint8_t* data, int size,
                                std::int64_t receive_utime) {
  ++received_count_;
  if (on_message_) on_message_(RawMessage{channel, data, size, receive_utime});
}

}  // namespace nhms
