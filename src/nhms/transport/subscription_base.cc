#include "nhms/transport/subscription_base.h"

#include <algorithm>
#include <memory>
#include <utility>

#include <glib.h>

namespace nhms::internal {

SubscriptionBase::SubscriptionBase(Transport& transport, const std::string& channel_regex,
                                   std::string exact_channel)
    : transport_(&transport), exact_channel_(std::move(exact_channel)) {
  transport.subscriptions_.push_back(this);
  try {
    transport.Subscribe(*this, channel_regex);
  } catch (...) {
    transport.subscriptions_.pop_back();
    transport.Unsubscribe(*this);
    throw;
  }
}

SubscriptionBase::~SubscriptionBase() {
  if (transport_ == nullptr) return;
  auto& registered = transport_->subscriptions_;
  registered.erase(std::remove(registered.begin(), registered.end(), this), registered.end());
  transport_->Unsubscribe(*this);
}

bool SubscriptionBase::Authentic(const std::string& channel, const std::uint8_t* data,
                                 int size) const {
  if (transport_ == nullptr || !transport_->authenticator_) return true;
  return transport_->authenticator_->Verifies(channel, data, size);
}

std::string ExactChannelRegex(const std::string& channel) {
  std::unique_ptr<gchar, decltype(&g_free)> escaped(
      g_regex_escape_string(channel.c_str(), static_cast<gint>(channel.size())), &g_free);
  return escaped.get();
}

}  // namespace nhms::internal
