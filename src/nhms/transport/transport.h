#pragma once
// What the loop's two ends need of a message bus: publish typed messages, and pump received ones
// into subscriptions that keep the latest value (subscription.h) or see every raw message
// (raw_subscription.h). LCM between processes (lcm_transport.h), a queue within one
// (in_process_transport.h).
//
// Single-threaded: publish, handle and read subscriptions from one thread. Subscriptions hold a
// reference to their transport; one that outlives it goes quiet instead of dangling.
//
// Authenticated (Authenticate): every message of a type that carries a mac
// (message_authenticator.h) is signed as it is published, and one received that does not check
// is counted by its subscription and never delivered. Without a key (--insecure) nothing is
// signed or checked.

#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nhms/transport/message_authenticator.h"

namespace nhms {
namespace internal {
class SubscriptionBase;
}

struct TransportStats {
  std::int64_t published = 0;       // messages handed on
  std::int64_t dropped = 0;         // messages the drop filter held back (LCM's test hook)
  std::int64_t publish_errors = 0;  // messages that failed to go out
  std::int64_t handled = 0;         // messages received and dispatched to subscriptions
};

class Transport {
 public:
  Transport() = default;
  virtual ~Transport();
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  // Encodes and sends `message` (an lcm-gen type). A send that fails is counted in
  // stats().publish_errors, not thrown: lockstep recovers losses.
  template <class Msg>
  void Publish(const std::string& channel, const Msg& message) {
    buffer_.resize(static_cast<std::size_t>(message.getEncodedSize()));
    const int size = message.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
    if constexpr (kCarriesMac<Msg>) {
      if (authenticator_) authenticator_->Sign(channel, buffer_.data(), size);
    }
    PublishBytes(channel, buffer_.data(), size);
  }
  virtual void PublishBytes(const std::string& channel, const void* data, int size) = 0;

  // Waits up to `timeout` for a message, then handles everything already queued without waiting
  // again. Returns the number of messages handled. An exception thrown by a subscription's
  // handler is rethrown here, after the rest of the queue has been handled.
  virtual int HandleFor(std::chrono::milliseconds timeout) = 0;

  // Handles everything already queued, without waiting: afterwards each subscription's latest()
  // is the newest message sent.
  int Drain() { return HandleFor(std::chrono::milliseconds(0)); }

  // Handles messages until `done()` holds or `timeout` has passed; returns done().
  bool HandleUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout);

  // From now on the messages that carry a mac are signed and checked under `key`.
  void Authenticate(const MessageKey& key) {
    authenticator_ = std::make_unique<MessageAuthenticator>(key);
  }
  bool authenticated() const { return authenticator_ != nullptr; }

  const TransportStats& stats() const { return stats_; }

 protected:
  friend class internal::SubscriptionBase;

  // A subscription starts (its messages are delivered from now on) and ends. Subscribe throws
  // InputError when the regex cannot be taken.
  virtual void Subscribe(internal::SubscriptionBase& subscription,
                         const std::string& channel_regex) = 0;
  virtual void Unsubscribe(internal::SubscriptionBase& subscription) = 0;

  // One received message to one subscription; what its handler throws is kept for
  // RethrowHandlerError (it must not unwind through LCM's C code).
  void Deliver(internal::SubscriptionBase& subscription, const std::string& channel,
               const std::uint8_t* data, int size, std::int64_t receive_utime);
  void RethrowHandlerError();
  static const std::string& ExactChannelOf(const internal::SubscriptionBase& subscription);

  TransportStats stats_;
  std::vector<internal::SubscriptionBase*> subscriptions_;  // in the order they started

 private:
  std::vector<std::uint8_t> buffer_;                     // reused encode buffer
  std::unique_ptr<MessageAuthenticator> authenticator_;  // null: insecure
  std::exception_ptr handler_error_;                     // first error of a handler, to rethrow
};

}  // namespace nhms
