#pragma once
// What a node tells of the messages it refused because their MAC did not check (docs/interfaces.md,
// authentication): the newest one's channel and whom it claims to be, for the status, and one
// line on stderr for the first on each channel (so a flood of forgeries cannot flood stderr).

#include <set>
#include <string>
#include <utility>

#include "nhms/transport/messages.h"

namespace nhms {

// Whom a message claims to have sent it (its content is not to be trusted: it did not check).
std::string ClaimedSender(const command_t& message);
std::string ClaimedSender(const sensor_t& message);
std::string ClaimedSender(const sim_status_t& message);
std::string ClaimedSender(const setpoint_t& message);

class UnauthenticatedSenders {
 public:
  // One refused message on `channel` claiming `claim`.
  template <class Msg>
  void Refused(const std::string& channel, const Msg& message) {
    Note(channel, ClaimedSender(message));
  }

  // "NHMS_COMMAND: claims controller pi (pid 12, session ...)"; "" before the first.
  const std::string& newest() const { return newest_; }

 private:
  void Note(const std::string& channel, const std::string& claim);

  std::string newest_;
  std::set<std::string> channels_told_;  // the channels named on stderr
};

}  // namespace nhms
