#include "nhms/transport/session_id.h"

#include <cinttypes>
#include <cstdio>
#include <random>

#include <unistd.h>

namespace nhms {

std::int64_t NewSessionId() {
  std::random_device entropy;
  const auto pid = static_cast<std::uint64_t>(getpid()) & 0xffffffffu;
  // pid > 0, so the id is never 0.
  return static_cast<std::int64_t>((pid << 32) |
                                   (static_cast<std::uint64_t>(entropy()) & 0xffffffffu));
}

std::int64_t ProcessOfSession(std::int64_t session) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(session) >> 32);
}

std::string DescribeSession(std::int64_t session) {
  const auto id = static_cast<std::uint64_t>(session);
  char text[64];
  std::snprintf(text, sizeof text, "pid %" PRId64 ", session %016" PRIx64,
                ProcessOfSession(session), id);
  return text;
}

}  // namespace nhms
