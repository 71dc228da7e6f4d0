#include "nhms/transport/in_process_transport.h"

#include <thread>
#include <utility>

#include <glib.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

std::int64_t WallClockUtime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

InProcessTransport::~InProcessTransport() {
  for (const auto& [subscription, regex] : regexes_) g_regex_unref(static_cast<GRegex*>(regex));
}

void InProcessTransport::Subscribe(internal::SubscriptionBase& subscription,
                                   const std::string& channel_regex) {
  by_channel_.clear();
  if (!ExactChannelOf(subscription).empty()) return;
  // Anchored, as LCM takes a subscription's regex.
  GRegex* regex = g_regex_new(("^" + channel_regex + "$").c_str(), G_REGEX_OPTIMIZE,
                              static_cast<GRegexMatchFlags>(0), nullptr);
  if (regex == nullptr) {
    throw InputError("in-process transport: cannot subscribe to channel regex '" + channel_regex +
                     "'");
  }
  regexes_[&subscription] = regex;
}

void InProcessTransport::Unsubscribe(internal::SubscriptionBase& subscription) {
  by_channel_.clear();
  const auto it = regexes_.find(&subscription);
  if (it == regexes_.end()) return;
  g_regex_unref(static_cast<GRegex*>(it->second));
  regexes_.erase(it);
}

const std::vector<internal::SubscriptionBase*>& InProcessTransport::SubscribersOf(
    const std::string& channel) {
  const auto known = by_channel_.find(channel);
  if (known != by_channel_.end()) return known->second;
  std::vector<internal::SubscriptionBase*>& takers = by_channel_[channel];
  for (internal::SubscriptionBase* subscription : subscriptions_) {
    const auto regex = regexes_.find(subscription);
    const bool takes = regex == regexes_.end()
                           ? ExactChannelOf(*subscription) == channel
                           : g_regex_match(static_cast<GRegex*>(regex->second), channel.c_str(),
                                           static_cast<GRegexMatchFlags>(0), nullptr);
    if (takes) takers.push_back(subscription);
  }
  return takers;
}

void InProcessTransport::PublishBytes(const std::string& channel, const void* data, int size) {
  if (used_ == queue_.size()) queue_.emplace_back();
  Message& slot = queue_[used_++];
  slot.channel = channel;
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  slot.bytes.assign(bytes, bytes + size);
  ++stats_.published;
}

int InProcessTransport::HandleFor(std::chrono::milliseconds timeout) {
  if (head_ == used_) {
    if (timeout.count() > 0) std::this_thread::sleep_for(timeout);
    return 0;
  }
  int handled = 0;
  while (head_ < used_) {
    std::swap(current_, queue_[head_++]);
    const std::int64_t receive_utime = WallClockUtime();
    // A copy: a handler may start or end a subscription.
    const std::vector<internal::SubscriptionBase*> takers = SubscribersOf(current_.channel);
    for (internal::SubscriptionBase* subscription : takers) {
      Deliver(*subscription, current_.channel, current_.bytes.data(),
              static_cast<int>(current_.bytes.size()), receive_utime);
    }
    ++handled;
  }
  head_ = used_ = 0;
  stats_.handled += handled;
  RethrowHandlerError();
  return handled;
}

}  // namespace nhms
