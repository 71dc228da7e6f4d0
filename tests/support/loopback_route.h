#pragma once
// udpm stays on this machine: every udpm test first asserts multicast is routed through loopback,
// and uses its own port with ttl=0.

#include <string>

#include <gtest/gtest.h>

namespace nhms::test {

inline constexpr char kMulticastGroup[] = "239.255.76.67";

// udpm on the test's own port (76NN), ttl=0.
std::string UdpmUrl(int port);

// What `ip route get 239.255.76.67` prints (stdout and stderr).
std::string IpRouteGet();

// Passes when that route goes via dev lo; otherwise says what it goes via and how to fix it.
::testing::AssertionResult MulticastRoutedThroughLoopback();

}  // namespace nhms::test
