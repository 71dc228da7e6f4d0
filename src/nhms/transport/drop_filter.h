#pragma once
// Test hook: drops a seeded share of the messages a process publishes, to show that lockstep
// recovers lost packets (issue 4). Each process filters what it publishes, so the sim's filter
// acts on sim -> ctrl traffic and the ctrl's on ctrl -> sim. Off unless asked for.
//
// Environment (read by LcmTransport, so every nhms program honours it):
//   NHMS_TEST_DROP_RATE      probability in [0, 1] that a publish is dropped (unset or 0: off)
//   NHMS_TEST_DROP_SEED      unsigned integer seed (default 1); the same seed drops the same
//   messages NHMS_TEST_DROP_CHANNELS  comma-separated channels to filter (default: every channel)

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace nhms {

struct DropFilterConfig {
  double rate = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> channels;  // empty: every channel

  // Throws InputError naming the variable when one is malformed.
  static DropFilterConfig FromEnvironment();
};

class DropFilter {
 public:
  explicit DropFilter(const DropFilterConfig& config = {});  // InputError if rate is not in [0, 1]

  // One seeded draw per publish on a filtered channel; true: do not send it.
  bool ShouldDrop(const std::string& channel);

  bool enabled() const { return config_.rate > 0; }
  const DropFilterConfig& config() const { return config_; }

 private:
  bool Filters(const std::string& channel) const;

  DropFilterConfig config_;
  std::mt19937_64 generator_;
};

}  // namespace nhms
