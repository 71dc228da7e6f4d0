#include "nhms/transport/drop_filter.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

const char* Environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : nullptr;
}

void RequireRate(const std::string& where, double rate) {
  if (!(rate >= 0 && rate <= 1)) {
    throw InputError(where + ": drop rate must be in [0, 1] (got " + std::to_string(rate) + ")");
  }
}

}  // namespace

DropFilterConfig DropFilterConfig::FromEnvironment() {
  DropFilterConfig config;
  if (const char* text = Environment("NHMS_TEST_DROP_RATE")) {
    char* end = nullptr;
    config.rate = std::strtod(text, &end);
    if (*end != '\0' || !std::isfinite(config.rate)) {
      throw InputError(std::string("NHMS_TEST_DROP_RATE: '") + text + "' is not a number");
    }
    RequireRate("NHMS_TEST_DROP_RATE", config.rate);
  }
  if (const char* text = Environment("NHMS_TEST_DROP_SEED")) {
    char* end = nullptr;
    errno = 0;
    config.seed = std::strtoull(text, &end, 10);
    if (*end != '\0' || errno == ERANGE || *text == '-') {
      throw InputError(std::string("NHMS_TEST_DROP_SEED: '") + text +
                       "' is not an unsigned integer");
    }
  }
  if (const char* text = Environment("NHMS_TEST_DROP_CHANNELS")) {
    const std::string list = text;
    std::size_t begin = 0;
    while (begin <= list.size()) {
      const std::size_t end = std::min(list.find(',', begin), list.size());
      if (end > begin) config.channels.push_back(list.substr(begin, end - begin));
      begin = end + 1;
    }
  }
  return config;
}

DropFilter::DropFilter(const DropFilterConfig& config) : config_(config), generator_(config.seed) {
  RequireRate("drop filter", config_.rate);
}

bool DropFilter::Filters(const std::string& channel) const {
  return config_.channels.empty() || std::find(config_.channels.begin(), config_.channels.end(),
                                               channel) != config_.channels.end();
}

bool DropFilter::ShouldDrop(const std::string& channel) {
  if (!enabled() || !Filters(channel)) return false;
  // 53 random bits to a double in [0, 1): the same on every platform, unlike
  // std::uniform_real_distribution.
  const double draw = static_cast<double>(generator_() >> 11) * 0x1.0p-53;
  return draw < config_.rate;
}

}  // namespace nhms
