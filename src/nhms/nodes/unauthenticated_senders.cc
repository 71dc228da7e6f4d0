#include "nhms/nodes/unauthenticated_senders.h"

#include "nhms/core/message_text.h"
#include "nhms/core/program.h"
#include "nhms/transport/session_id.h"

namespace nhms {

std::string ClaimedSender(const command_t& message) {
  // The name is the sender's to choose: at most a short printable prefix of it is repeated.
  std::string name;
  for (const char c : message.controller.substr(0, 32)) name += (c >= 0x20 && c < 0x7f) ? c : '?';
  return "controller '" + name + "' (" + DescribeSession(message.controller_session) + ")";
}

std::string ClaimedSender(const sensor_t& message) {
  return "sim (" + DescribeSession(message.sim_session) + ")";
}

std::string ClaimedSender(const sim_status_t& message) {
  return "sim (" + DescribeSession(message.sim_session) + ")";
}

std::string ClaimedSender(const setpoint_t& message) {
  return "a setpoint of " + FormatNumber(message.position * 1000, 6) + " mm (no sender named)";
}

void UnauthenticatedSenders::Note(const std::string& channel, const std::string& claim) {
  newest_ = channel + ": claims " + claim;
  if (!channels_told_.insert(channel).second) return;
  PrintNotice(channel +
              ": refusing messages whose MAC does not check (another key, or forged; "
              "first: claims " +
              claim + "): counted as unauthenticated, never acted on");
}

}  // namespace nhms
