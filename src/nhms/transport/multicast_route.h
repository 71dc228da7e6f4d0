#pragma once
// Where the kernel sends LCM's multicast packets. LCM's udpm sockets leave the choice of device to
// the routing table (no IP_MULTICAST_IF), so the route of the group decides whether traffic stays
// on this machine: it must go through loopback, with multicast enabled on it.

#include <string>

namespace nhms {

struct MulticastRoute {
  std::string device;      // e.g. "lo"; empty when the kernel has no route
  bool multicast = false;  // the device has IFF_MULTICAST set
};

// Asks the kernel over rtnetlink (RTM_GETROUTE for the group, the question `ip route get GROUP`
// asks) and the device flags over SIOCGIFFLAGS. Throws RuntimeFault if the kernel cannot be asked.
MulticastRoute QueryMulticastRoute(const std::string& group);

// Throws a one-line InputError naming the URL, the device and the fix
// (`ip link set lo multicast on; ip route replace 224.0.0.0/4 dev lo`) unless the route goes
// through "lo" with multicast on. Separate from the query so tests can inject a route.
void RequireLoopbackRoute(const std::string& url, const std::string& group,
                          const MulticastRoute& route);

}  // namespace nhms
