#include "nhms/transport/lcm_url.h"

#include <algorithm>
#include <cstdlib>

#include <arpa/inet.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

constexpr int kLcmDefaultPort = 7667;  // lcm_udpm.c, when the URL names no port

[[noreturn]] void Refuse(const std::string& url, const std::string& why) {
  throw InputError("LCM url '" + url + "': " + why);
}

int ParseInt(const std::string& url, const std::string& what, const std::string& text) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < 0 || value > 65535) {
    Refuse(url, what + " '" + text + "' is not a number in [0, 65535]");
  }
  return static_cast<int>(value);
}

void ParseUdpm(const std::string& rest, LcmUrl& url) {
  const std::string network = rest.substr(0, rest.find('?'));
  const std::string options = rest.size() > network.size() ? rest.substr(network.size() + 1) : "";
  const auto colon = network.find(':');
  url.group = network.substr(0, colon);
  url.port = colon == std::string::npos ? kLcmDefaultPort
                                        : ParseInt(url.text, "port", network.substr(colon + 1));
  in_addr addr{};
  if (inet_pton(AF_INET, url.group.c_str(), &addr) != 1) {
    Refuse(url.text, "'" + url.group + "' is not an IPv4 address");
  }
  if (!IN_MULTICAST(ntohl(addr.s_addr))) {
    Refuse(url.text, url.group + " is not a multicast group (224.0.0.0/4)");
  }
  if (url.port == 0) Refuse(url.text, "port 0 is not a port");

  std::size_t begin = 0;
  while (begin < options.size()) {
    const std::size_t end = std::min(options.find('&', begin), options.size());
    const std::string option = options.substr(begin, end - begin);
    const auto eq = option.find('=');
    if (option.substr(0, eq) == "ttl") {
      url.ttl = ParseInt(url.text, "ttl", eq == std::string::npos ? "" : option.substr(eq + 1));
      if (url.ttl != 0) {
        Refuse(url.text, "ttl=" + std::to_string(url.ttl) +
                             " would let LCM traffic leave this machine; nhms uses ttl=0");
      }
    }
    begin = end + 1;
  }
}

}  // namespace

std::string DefaultLcmUrl() {
  const char* env = std::getenv("LCM_DEFAULT_URL");
  return env != nullptr && *env != '\0' ? env : kDefaultLcmUrl;
}

std::string ResolveLcmUrl(const std::string& url) { return url.empty() ? DefaultLcmUrl() : url; }

LcmUrl ParseLcmUrl(const std::string& text) {
  LcmUrl url;
  url.text = ResolveLcmUrl(text);
  const auto sep = url.text.find("://");
  if (sep == std::string::npos) {
    Refuse(url.text, "expected provider://network?options, e.g. " + std::string(kDefaultLcmUrl));
  }
  url.provider = url.text.substr(0, sep);
  if (url.provider == "udpm") {
    ParseUdpm(url.text.substr(sep + 3), url);
  } else if (url.provider != "memq" && url.provider != "file") {
    Refuse(url.text, "provider '" + url.provider +
                         "' not supported (nhms uses udpm:// with ttl=0, memq:// or file://)");
  }
  return url;
}

}  // namespace nhms
