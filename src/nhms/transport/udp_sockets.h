#pragma once
// The UDP sockets of this process bound to a port: how LcmTransport finds LCM's udpm receive
// socket (LCM 1.3.1 does not hand it out) to put its channel filter on (channel_filter.h).

#include <vector>

namespace nhms {

// File descriptors of this process's IPv4 UDP sockets bound to `port`, in ascending order.
std::vector<int> UdpSocketsBoundTo(int port);

}  // namespace nhms
