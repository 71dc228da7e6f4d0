#include "nhms/transport/channel_names.h"

#include <algorithm>
#include <cctype>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

constexpr std::size_t kMaxChannelLength = 63;  // LCM_MAX_CHANNEL_NAME_LENGTH in lcm.h
constexpr std::size_t kLongestSuffix = sizeof("CONTROLLER_STATE") - 1;

}  // namespace

ChannelNames::ChannelNames(const std::string& channel_prefix)
    : prefix(channel_prefix),
      sensor(channel_prefix + "SENSOR"),
      command(channel_prefix + "COMMAND"),
      controller_state(channel_prefix + "CONTROLLER_STATE"),
      plant_state(channel_prefix + "PLANT_STATE"),
      sim_status(channel_prefix + "SIM_STATUS"),
      setpoint(channel_prefix + "SETPOINT"),
      setpoint_answer(channel_prefix + "SETPOINT_ANSWER"),
      reference(channel_prefix + "REFERENCE") {
  const bool valid_chars = std::all_of(prefix.begin(), prefix.end(),
                                       [](unsigned char c) { return std::isalnum(c) || c == '_'; });
  if (!valid_chars) {
    throw InputError("channel prefix '" + prefix + "': use letters, digits and '_' only");
  }
  if (prefix.size() + kLongestSuffix > kMaxChannelLength) {
    throw InputError("channel prefix '" + prefix + "': too long, LCM channel names have at most " +
                     std::to_string(kMaxChannelLength) + " characters (prefix at most " +
                     std::to_string(kMaxChannelLength - kLongestSuffix) + ")");
  }
}

std::vector<std::string> ChannelNames::all() const {
  return {sensor,     command,  controller_state, plant_state,
          sim_status, setpoint, setpoint_answer,  reference};
}

}  // namespace nhms
