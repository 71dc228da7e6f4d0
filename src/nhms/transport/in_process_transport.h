#pragma once
// The Transport of one process's closed loop (closed_loop.h): a published message waits in this
// transport's queue, and handling it hands it to this transport's subscriptions, none other's, in
// the order published. No network, no system call, no global: one per run, so runs in threads
// never meet. What LCM's memq:// provider does, without its pipe and locks.

#include <chrono>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "nhms/transport/transport.h"

namespace nhms {

class InProcessTransport final : public Transport {
 public:
  InProcessTransport() = default;
  ~InProcessTransport() override;

  void PublishBytes(const std::string& channel, const void* data, int size) override;
  // Nothing queued: nothing can come but from this thread, so this sleeps `timeout` and returns 0.
  int HandleFor(std::chrono::milliseconds timeout) override;

 private:
  struct Message {
    std::string channel;
    std::vector<std::uint8_t> bytes;
  };

  void Subscribe(internal::SubscriptionBase& subscription,
                 const std::string& channel_regex) override;
  void Unsubscribe(internal::SubscriptionBase& subscription) override;
  // The subscriptions that take `channel`, in the order they started.
  const std::vector<internal::SubscriptionBase*>& SubscribersOf(const std::string& channel);

  // Slots [head_, used_) wait; a slot's buffers are kept for reuse once it has been handled.
  std::vector<Message> queue_;
  std::size_t head_ = 0;
  std::size_t used_ = 0;
  Message current_;  // the message being handled (its subscribers may publish meanwhile)
  // The GRegex of each subscription that takes more than one exact channel.
  std::unordered_map<const internal::SubscriptionBase*, void*> regexes_;
  std::unordered_map<std::string, std::vector<internal::SubscriptionBase*>> by_channel_;
};

}  // namespace nhms
