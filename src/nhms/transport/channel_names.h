#pragma once
// The LCM channels of one experiment: a common prefix (default "NHMS_", docs/interfaces.md) and a
// fixed suffix per message type, so two experiments on one machine can keep apart with two
// prefixes.

#include <string>
#include <vector>

namespace nhms {

inline constexpr char kDefaultChannelPrefix[] = "NHMS_";

struct ChannelNames {
  // Throws InputError when the prefix has characters other than letters, digits and '_', or
  // makes a channel name longer than LCM allows.
  explicit ChannelNames(const std::string& prefix = kDefaultChannelPrefix);

  std::vector<std::string> all() const;  // the eight channels, in the order declared below

  std::string prefix;
  std::string sensor;            // sensor_t, sim -> ctrl
  std::string command;           // command_t, ctrl -> sim
  std::string controller_state;  // controller_state_t, ctrl -> monitors
  std::string plant_state;       // plant_state_t, sim -> monitors
  std::string sim_status;        // sim_status_t, sim -> monitors
  std::string setpoint;          // setpoint_t, user -> ctrl
  std::string setpoint_answer;   // setpoint_answer_t, the setpoints' follower -> user
  std::string reference;  // reference_t, the scenario's owner (sim or ctrl) -> ctrl, monitors
};

}  // namespace nhms
