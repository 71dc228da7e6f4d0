#include "support/loopback_route.h"

#include "support/background_program.h"

namespace nhms::test {

std::string UdpmUrl(int port) {
  return "udpm://" + std::string(kMulticastGroup) + ":" + std::to_string(port) + "?ttl=0";
}

std::string IpRouteGet() {
  const ProgramResult route =
      RunToEnd("ip", {"route", "get", kMulticastGroup}, {}, std::chrono::seconds(5));
  return route.out + route.err;
}

::testing::AssertionResult MulticastRoutedThroughLoopback() {
  const std::string route = IpRouteGet();
  if ((" " + route).find(" dev lo ") != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "udpm tests need multicast routed through loopback; `ip route get " << kMulticastGroup
         << "` says: " << route
         << "fix: sudo ip link set lo multicast on && sudo ip route replace 224.0.0.0/4 dev lo";
}

}  // namespace nhms::test
