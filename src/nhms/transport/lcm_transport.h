#pragma once
// nhms's one way onto LCM: a small layer over lcm::LCM that refuses URLs that could leave this
// machine, publishes typed messages, and pumps received messages into subscriptions that keep the
// latest value (subscription.h) or see every raw message (raw_subscription.h).
//
// Single-threaded: publish, handle and read subscriptions from one thread. Subscriptions hold a
// reference to their transport; one that outlives it goes quiet instead of dangling.

#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nhms/transport/drop_filter.h"
#include "nhms/transport/lcm_url.h"

namespace lcm {
class LCM;
}

namespace nhms {
namespace internal {
class SubscriptionBase;
}

struct TransportStats {
  std::int64_t published = 0;       // messages handed to LCM
  std::int64_t dropped = 0;         // messages the drop filter held back (test hook)
  std::int64_t publish_errors = 0;  // messages LCM failed to send
  std::int64_t handled = 0;         // messages received and dispatched to subscriptions
};

class LcmTransport {
 public:
  // Opens LCM on `url` ("" = LCM's default: $LCM_DEFAULT_URL, else kDefaultLcmUrl; the nhms
  // programs always pass one). Before LCM starts, a udpm URL must have ttl=0 and a multicast
  // route through loopback (RequireLoopbackRoute); then LCM must come up and, for udpm, pass its
  // self-test. Each failure is a one-line InputError naming the URL and the fix.
  // Reads the drop-filter test hook from the environment (drop_filter.h).
  explicit LcmTransport(const std::string& url);
  ~LcmTransport();
  LcmTransport(const LcmTransport&) = delete;
  LcmTransport& operator=(const LcmTransport&) = delete;

  const LcmUrl& url() const { return url_; }

  // Encodes and sends `message` (an lcm-gen type) unless the drop filter holds it back.
  // A send that fails is counted in stats().publish_errors, not thrown: lockstep recovers losses.
  template <class Msg>
  void Publish(const std::string& channel, const Msg& message) {
    buffer_.resize(static_cast<std::size_t>(message.getEncodedSize()));
    const int size = message.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
    PublishBytes(channel, buffer_.data(), size);
  }
  void PublishBytes(const std::string& channel, const void* data, int size);

  // Waits up to `timeout` for a message, then handles everything already queued without waiting
  // again. Returns the number of messages handled. An exception thrown by a subscription's
  // handler is rethrown here, after LCM's C code has returned. RuntimeFault if LCM fails.
  int HandleFor(std::chrono::milliseconds timeout);

  // Handles everything already queued, without waiting: afterwards each subscription's latest()
  // is the newest message sent. (LCM 1.3.1's setQueueCapacity keeps the oldest, not the newest;
  // subscriptions here queue without bound and a drain walks the queue to its end.)
  int Drain() { return HandleFor(std::chrono::milliseconds(0)); }

  // Handles messages until `done()` holds or `timeout` has passed; returns done().
  bool HandleUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout);

  void SetDropFilter(const DropFilterConfig& config) { drop_filter_ = DropFilter(config); }
  const DropFilter& drop_filter() const { return drop_filter_; }
  const TransportStats& stats() const { return stats_; }

 private:
  friend class internal::SubscriptionBase;

  LcmUrl url_;
  std::unique_ptr<lcm::LCM> lcm_;
  DropFilter drop_filter_;
  TransportStats stats_;
  std::vector<std::uint8_t> buffer_;                      // reused encode buffer
  std::vector<internal::SubscriptionBase*> subscriptions_;  // to detach on destruction
  std::exception_ptr handler_error_;                      // first error of a handler, to rethrow
};

}  // namespace nhms
