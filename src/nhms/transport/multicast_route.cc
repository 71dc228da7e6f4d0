#include "nhms/transport/multicast_route.h"

#include <array>
#include <cerrno>
#include <cstring>

#include <arpa/inet.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

constexpr char kRouteFix[] =
    "fix: sudo ip link set lo multicast on && sudo ip route replace 224.0.0.0/4 dev lo";

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

[[noreturn]] void Fail(const std::string& what) {
  throw RuntimeFault("multicast route check: " + what + ": " + std::strerror(errno));
}

// The output interface index the kernel picks for `group`, or 0 when it has no route.
int RouteInterfaceIndex(const in_addr& group) {
  FileDescriptor sock(socket(AF_NETLINK, SOCK_DGRAM | SOCK_CLOEXEC, NETLINK_ROUTE));
  if (sock.get() < 0) Fail("netlink socket");

  struct {
    nlmsghdr header;
    rtmsg route;
    std::array<char, RTA_SPACE(sizeof(in_addr))> attributes;
  } request{};
  request.header.nlmsg_len = NLMSG_LENGTH(sizeof(rtmsg) + RTA_SPACE(sizeof(in_addr)));
  request.header.nlmsg_type = RTM_GETROUTE;
  request.header.nlmsg_flags = NLM_F_REQUEST;
  request.header.nlmsg_seq = 1;
  request.route.rtm_family = AF_INET;
  request.route.rtm_dst_len = 32;
  auto* destination = reinterpret_cast<rtattr*>(request.attributes.data());
  destination->rta_type = RTA_DST;
  destination->rta_len = RTA_LENGTH(sizeof(in_addr));
  std::memcpy(RTA_DATA(destination), &group, sizeof(in_addr));

  sockaddr_nl kernel{};
  kernel.nl_family = AF_NETLINK;
  if (sendto(sock.get(), &request, request.header.nlmsg_len, 0,
             reinterpret_cast<const sockaddr*>(&kernel), sizeof(kernel)) < 0) {
    Fail("netlink RTM_GETROUTE");
  }
  alignas(nlmsghdr) std::array<char, 8192> reply{};
  const ssize_t length = recv(sock.get(), reply.data(), reply.size(), 0);
  if (length < 0) Fail("netlink reply");

  int remaining = static_cast<int>(length);
  // NLMSG_OK spelled out: glibc's macro compares the unsigned length with an int, which Clang's
  // -Wsign-compare reports.
  const auto fits = [](const nlmsghdr* message, int bytes) {
    return bytes >= static_cast<int>(sizeof(nlmsghdr)) && message->nlmsg_len >= sizeof(nlmsghdr) &&
           message->nlmsg_len <= static_cast<unsigned>(bytes);
  };
  for (auto* message = reinterpret_cast<nlmsghdr*>(reply.data()); fits(message, remaining);
       message = NLMSG_NEXT(message, remaining)) {
    if (message->nlmsg_type == NLMSG_ERROR) return 0;  // e.g. ENETUNREACH: no route at all
    if (message->nlmsg_type != RTM_NEWROUTE) continue;
    auto* route = static_cast<rtmsg*>(NLMSG_DATA(message));
    int attributes_length = static_cast<int>(RTM_PAYLOAD(message));
    for (rtattr* attribute = RTM_RTA(route); RTA_OK(attribute, attributes_length);
         attribute = RTA_NEXT(attribute, attributes_length)) {
      if (attribute->rta_type == RTA_OIF) return *static_cast<int*>(RTA_DATA(attribute));
    }
  }
  return 0;
}

bool DeviceHasMulticast(const std::string& device) {
  FileDescriptor sock(socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (sock.get() < 0) Fail("inet socket");
  ifreq request{};
  std::strncpy(request.ifr_name, device.c_str(), IFNAMSIZ - 1);
  if (ioctl(sock.get(), SIOCGIFFLAGS, &request) < 0) Fail("SIOCGIFFLAGS " + device);
  return (request.ifr_flags & IFF_MULTICAST) != 0;
}

}  // namespace

MulticastRoute QueryMulticastRoute(const std::string& group) {
  in_addr address{};
  if (inet_pton(AF_INET, group.c_str(), &address) != 1) {
    throw InputError("multicast route check: '" + group + "' is not an IPv4 address");
  }
  MulticastRoute route;
  const int index = RouteInterfaceIndex(address);
  if (index == 0) return route;
  std::array<char, IF_NAMESIZE> name{};
  if (if_indextoname(static_cast<unsigned>(index), name.data()) == nullptr) Fail("if_indextoname");
  route.device = name.data();
  route.multicast = DeviceHasMulticast(route.device);
  return route;
}

void RequireLoopbackRoute(const std::string& url, const std::string& group,
                          const MulticastRoute& route) {
  const std::string where = "LCM url '" + url + "': multicast group " + group;
  if (route.device.empty()) {
    throw InputError(where + " has no route; " + kRouteFix);
  }
  if (route.device != "lo") {
    throw InputError(where + " is routed via dev " + route.device +
                     ", not loopback, so LCM traffic could leave this machine; " + kRouteFix);
  }
  if (!route.multicast) {
    throw InputError(where + " is routed via dev lo but lo has multicast off; " + kRouteFix);
  }
}

}  // namespace nhms
