#include "nhms/transport/lcm_transport.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <iostream>
#include <iterator>
#include <memory>
#include <utility>

#include <lcm/lcm-cpp.hpp>
#include <sys/socket.h>

#include "nhms/core/errors.h"
#include "nhms/transport/channel_filter.h"
#include "nhms/transport/multicast_route.h"
#include "nhms/transport/udp_sockets.h"

namespace nhms {
namespace {

constexpr int kReceiveBufferBytes = 4 << 20;

LcmUrl CheckedUrl(const std::string& url) {
  LcmUrl parsed = ParseLcmUrl(url);
  if (parsed.provider == "udpm") {
    RequireLoopbackRoute(parsed.text, parsed.group, QueryMulticastRoute(parsed.group));
  }
  return parsed;
}

DropFilter DropFilterFromEnvironment() {
  DropFilter filter(DropFilterConfig::FromEnvironment());
  if (filter.enabled()) {
    std::cerr << "nhms: test hook NHMS_TEST_DROP_RATE=" << filter.config().rate
              << " drops published messages (seed " << filter.config().seed << ")\n";
  }
  return filter;
}

}  // namespace

LcmTransport::LcmTransport(const std::string& url)
    : url_(CheckedUrl(url)),
      lcm_(std::make_unique<lcm::LCM>(url_.text)),
      drop_filter_(DropFilterFromEnvironment()) {
  if (!lcm_->good()) {
    throw InputError("LCM url '" + url_.text + "': LCM could not start on it (lcm_create failed)");
  }
  if (url_.provider != "udpm") return;
  // udpm runs its self-test (a message to itself) when first asked for its socket: do it now, so a
  // broken setup fails at start-up with a message rather than in the first handle. That also
  // opens its receive socket: the one on the port that was not there before.
  const std::vector<int> before = UdpSocketsBoundTo(url_.port);
  if (lcm_->getFileno() < 0) {
    throw InputError("LCM url '" + url_.text +
                     "': LCM's udpm self-test failed (multicast does not loop back); fix: sudo ip "
                     "link set lo multicast on && sudo ip route replace 224.0.0.0/4 dev lo");
  }
  std::vector<int> opened;
  const std::vector<int> after = UdpSocketsBoundTo(url_.port);
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(),
                      std::back_inserter(opened));
  // Not found for certain (another thread opening one meanwhile): no filter, as LCM alone.
  if (opened.size() == 1) receive_socket_ = opened.front();
  // A lockstep run sends ~40 000 messages a second; the kernel's default buffer (~270 of them)
  // overflows when a busy machine keeps a listener's receive thread off the CPU for a few ms.
  // Capped by net.core.rmem_max; a URL's own recv_buf_size is LCM's and wins.
  if (receive_socket_ >= 0 && url_.text.find("recv_buf_size") == std::string::npos) {
    const int bytes = kReceiveBufferBytes;
    setsockopt(receive_socket_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
  }
  RefreshChannelFilter();
}

void LcmTransport::RefreshChannelFilter() {
  if (receive_socket_ < 0) return;
  std::vector<std::string> channels;
  bool pass_all = false;
  for (const internal::SubscriptionBase* subscription : subscriptions_) {
    const std::string& channel = ExactChannelOf(*subscription);
    if (channel.empty()) pass_all = true;  // a regex: every channel
    channels.push_back(channel);
  }
  if (!SetChannelFilter(receive_socket_, channels, pass_all)) {
    SetChannelFilter(receive_socket_, {}, /*pass_all=*/true);
  }
}

LcmTransport::~LcmTransport() = default;

void LcmTransport::Subscribe(internal::SubscriptionBase& subscription,
                             const std::string& channel_regex) {
  // The kernel's filter lets the channel through before LCM is asked for it.
  RefreshChannelFilter();
  auto native = std::make_unique<NativeSubscription>(NativeSubscription{this, &subscription});
  native->lcm = lcm_->subscribeFunction(
      channel_regex,
      +[](const lcm::ReceiveBuffer* buffer, const std::string& channel, NativeSubscription* self) {
        self->transport->Deliver(*self->ours, channel,
                                 static_cast<const std::uint8_t*>(buffer->data),
                                 static_cast<int>(buffer->data_size), buffer->recv_utime);
      },
      native.get());
  if (native->lcm == nullptr) {
    throw InputError("LCM url '" + url_.text + "': cannot subscribe to channel regex '" +
                     channel_regex + "'");
  }
  // LCM drops the newest message of a subscription whose queue is full (default 30), which
  // would make a drain end on a stale message; 0 = unbounded, so a drain ends on the newest.
  native->lcm->setQueueCapacity(0);
  native_.push_back(std::move(native));
}

void LcmTransport::Unsubscribe(internal::SubscriptionBase& subscription) {
  const auto it = std::find_if(native_.begin(), native_.end(),
                               [&](const auto& native) { return native->ours == &subscription; });
  if (it != native_.end()) {
    lcm_->unsubscribe((*it)->lcm);
    native_.erase(it);
  }
  RefreshChannelFilter();
}

void LcmTransport::PublishBytes(const std::string& channel, const void* data, int size) {
  if (drop_filter_.ShouldDrop(channel)) {
    ++stats_.dropped;
    return;
  }
  if (lcm_->publish(channel, data, static_cast<unsigned>(size)) == 0) {
    ++stats_.published;
  } else {
    ++stats_.publish_errors;
  }
}

int LcmTransport::HandleFor(std::chrono::milliseconds timeout) {
  using std::chrono::milliseconds;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int handled = 0;
  for (;;) {
    // Up to the deadline for the first message, then what is queued without waiting.
    const milliseconds left =
        handled > 0
            ? milliseconds(0)
            : std::max(std::chrono::ceil<milliseconds>(deadline - std::chrono::steady_clock::now()),
                       milliseconds(0));
    errno = 0;  // LCM returns -1 for other failures too: only select's EINTR is waited through
    const int result = lcm_->handleTimeout(static_cast<int>(left.count()));
    if (result < 0) {
      // A signal with a handler (our stop signals, a profiler's or libFuzzer's timer) cut
      // LCM's select short: no failure, wait on for what is left.
      if (errno == EINTR) continue;
      throw RuntimeFault("LCM url '" + url_.text + "': handling messages failed");
    }
    if (result == 0) break;
    ++handled;
  }
  stats_.handled += handled;
  RethrowHandlerError();
  return handled;
}

}  // namespace nhms
