#include "nhms/transport/lcm_transport.h"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <iostream>
#include <utility>

#include "nhms/core/errors.h"
#include "nhms/transport/multicast_route.h"
#include "nhms/transport/subscription_base.h"

namespace nhms {
namespace {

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
  // udpm runs its self-test (a message to itself) when first asked for its socket: do it now, so a
  // broken setup fails at start-up with a message rather than in the first handle.
  if (url_.provider == "udpm" && lcm_->getFileno() < 0) {
    throw InputError("LCM url '" + url_.text +
                     "': LCM's udpm self-test failed (multicast does not loop back); fix: sudo ip "
                     "link set lo multicast on && sudo ip route replace 224.0.0.0/4 dev lo");
  }
}

LcmTransport::~LcmTransport() {
  for (internal::SubscriptionBase* subscription : subscriptions_) subscription->Detach();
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
  int handled = 0;
  int wait_ms = static_cast<int>(std::max<std::chrono::milliseconds::rep>(timeout.count(), 0));
  for (;;) {
    const int result = lcm_->handleTimeout(wait_ms);
    if (result < 0) {
      throw RuntimeFault("LCM url '" + url_.text + "': handling messages failed");
    }
    if (result == 0) break;
    ++handled;
    wait_ms = 0;
  }
  stats_.handled += handled;
  if (handler_error_) std::rethrow_exception(std::exchange(handler_error_, nullptr));
  return handled;
}

bool LcmTransport::HandleUntil(const std::function<bool()>& done,
                               std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + timeout;
  while (!done()) {
    const auto remaining = deadline - Clock::now();
    if (remaining <= Clock::duration::zero()) return false;
    HandleFor(std::chrono::ceil<std::chrono::milliseconds>(remaining));
  }
  return true;
}

}  // namespace nhms
