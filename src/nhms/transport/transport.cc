#include "nhms/transport/transport.h"

#include <utility>

#include "nhms/transport/subscription_base.h"

namespace nhms {

Transport::~Transport() {
  for (internal::SubscriptionBase* subscription : subscriptions_) subscription->Detach();
}

bool Transport::HandleUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + timeout;
  while (!done()) {
    const auto remaining = deadline - Clock::now();
    if (remaining <= Clock::duration::zero()) return false;
    HandleFor(std::chrono::ceil<std::chrono::milliseconds>(remaining));
  }
  return true;
}

void Transport::Deliver(internal::SubscriptionBase& subscription, const std::string& channel,
                        const std::uint8_t* data, int size, std::int64_t receive_utime) {
  try {
    subscription.OnReceive(channel, data, size, receive_utime);
  } catch (...) {
    if (!handler_error_) handler_error_ = std::current_exception();
  }
}

void Transport::RethrowHandlerError() {
  if (handler_error_) std::rethrow_exception(std::exchange(handler_error_, nullptr));
}

const std::string& Transport::ExactChannelOf(const internal::SubscriptionBase& subscription) {
  return subscription.exact_channel_;
}

}  // namespace nhms
