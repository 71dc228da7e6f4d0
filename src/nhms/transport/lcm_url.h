#pragma once
// LCM URLs as nhms accepts them. LCM traffic never leaves this machine: udpm only with ttl=0 on a
// multicast group routed through loopback (multicast_route.h), memq:// in process, file:// logs.

#include <string>

namespace nhms {

// What the nhms programs pass when the user gives no --lcm-url; also LCM's own built-in default.
inline constexpr char kDefaultLcmUrl[] = "udpm://239.255.76.67:7667?ttl=0";

struct LcmUrl {
  std::string text;      // the URL as LCM gets it
  std::string provider;  // "udpm", "memq" or "file"
  std::string group;     // udpm: IPv4 multicast group, e.g. "239.255.76.67"
  int port = 0;          // udpm
  int ttl = 0;           // udpm; LCM's default when the URL has no ttl option is 0
};

// The default of every program's --lcm-url, as LCM's own tools have it (docs/interfaces.md):
// $LCM_DEFAULT_URL when set and not empty, else kDefaultLcmUrl. The one place that reads it.
std::string DefaultLcmUrl();

// "" resolves as LCM resolves it: DefaultLcmUrl(); any other URL is itself.
std::string ResolveLcmUrl(const std::string& url);

// Parses and applies the stay-on-this-machine rule; throws a one-line InputError naming the URL
// on a malformed URL, an unsupported provider, a non-multicast group or ttl > 0.
LcmUrl ParseLcmUrl(const std::string& text);

}  // namespace nhms
