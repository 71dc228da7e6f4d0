#pragma once
// nhms's one way onto LCM: the Transport (transport.h) over lcm::LCM, refusing URLs that could
// leave this machine.
//
// On udpm the kernel drops, before they wake LCM's receive thread, the packets of channels no
// subscription here takes (channel_filter.h); a regex subscription takes every channel.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "nhms/transport/drop_filter.h"
#include "nhms/transport/lcm_url.h"
#include "nhms/transport/transport.h"

namespace lcm {
class LCM;
class Subscription;
}  // namespace lcm

namespace nhms {

class LcmTransport final : public Transport {
 public:
  // Opens LCM on `url` ("" = LCM's default: $LCM_DEFAULT_URL, else kDefaultLcmUrl; the nhms
  // programs always pass one). Before LCM starts, a udpm URL must have ttl=0 and a multicast
  // route through loopback (RequireLoopbackRoute); then LCM must come up and, for udpm, pass its
  // self-test. Each failure is a one-line InputError naming the URL and the fix.
  // Reads the drop-filter test hook from the environment (drop_filter.h).
  explicit LcmTransport(const std::string& url);
  ~LcmTransport() override;

  const LcmUrl& url() const { return url_; }

  // Sends unless the drop filter holds the message back.
  void PublishBytes(const std::string& channel, const void* data, int size) override;

  // RuntimeFault if LCM fails. (LCM 1.3.1's setQueueCapacity keeps the oldest, not the newest;
  // subscriptions here queue without bound and a drain walks the queue to its end.)
  int HandleFor(std::chrono::milliseconds timeout) override;

  void SetDropFilter(const DropFilterConfig& config) { drop_filter_ = DropFilter(config); }

 private:
  void Subscribe(internal::SubscriptionBase& subscription,
                 const std::string& channel_regex) override;
  void Unsubscribe(internal::SubscriptionBase& subscription) override;

  // The receive socket's channel filter to the subscriptions' channels (channel_filter.h): called
  // with every subscription added (before LCM subscribes) and removed.
  void RefreshChannelFilter();

  LcmUrl url_;
  std::unique_ptr<lcm::LCM> lcm_;
  DropFilter drop_filter_;
  // LCM's subscription of one of ours; the context of LCM's callback.
  struct NativeSubscription {
    LcmTransport* transport;
    internal::SubscriptionBase* ours;
    lcm::Subscription* lcm = nullptr;
  };
  std::vector<std::unique_ptr<NativeSubscription>> native_;
  int receive_socket_ = -1;  // LCM's udpm receive socket, for the channel filter; -1: none
};

}  // namespace nhms
