#include "nhms/transport/subscription_base.h"

#include <glib.h>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <memory>

#include "nhms/core/errors.h"

namespace nhms::internal {

SubscriptionBase::SubscriptionBase(LcmTransport& transport, const std::string& channel_regex)
    : transport_(&transport) {
  native_ = transport.lcm_->subscribeFunction(channel_regex, &SubscriptionBase::Dispatch, this);
  if (native_ == nullptr) {
    throw InputError("LCM url '" + transport.url().text + "': cannot subscribe to channel regex '" +
                     channel_regex + "'");
  }
  // LCM drops the newest message of a subscription whose queue is full (default 30), which
  // would make a drain end on a stale message; 0 = unbounded, so a drain ends on the newest.
  native_->setQueueCapacity(0);
  transport.subscriptions_.push_back(this);
}

SubscriptionBase::~SubscriptionBase() {
  if (transport_ == nullptr) return;
  transport_->lcm_->unsubscribe(native_);
  auto& registered = transport_->subscriptions_;
  registered.erase(std::remove(registered.begin(), registered.end(), this), registered.end());
}

void SubscriptionBase::Detach() {
  transport_ = nullptr;
  native_ = nullptr;
}

void SubscriptionBase::Dispatch(const lcm::ReceiveBuffer* buffer, const std::string& channel,
                                SubscriptionBase* self) {
  // Exceptions must not unwind through LCM's C code: keep the first for HandleFor to rethrow.
  try {
    self->OnReceive(channel, static_cast<const std::uint8_t*>(buffer->data),
                    static_cast<int>(buffer->data_size), buffer->recv_utime);
  } catch (...) {
    if (!self->transport_->handler_error_) {
      self->transport_->handler_error_ = std::current_exception();
    }
  }
}

std::string ExactChannelRegex(const std::string& channel) {
  std::unique_ptr<gchar, decltype(&g_free)> escaped(
      g_regex_escape_string(channel.c_str(), static_cast<gint>(channel.size())), &g_free);
  return escaped.get();
}

}  // namespace nhms::internal
