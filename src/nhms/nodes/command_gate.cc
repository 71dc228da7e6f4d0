#include "nhms/nodes/command_gate.h"

#include <cmath>
#include <string>

#include "nhms/core/command_fields.h"
#include "nhms/core/errors.h"

namespace nhms {
namespace {

bool OutputsAreFinite(const command_t& command) {
  bool finite = true;
  ForEachControlOutput([&](const char* /*name*/, double x) { finite = finite && std::isfinite(x); },
                       command);
  return finite;
}

}  // namespace

CommandGate::CommandGate(double u_max, std::int64_t sim_session, Clock::duration takeover_after)
    : u_max_(u_max), sim_session_(sim_session), pairing_(takeover_after) {
  if (!(std::isfinite(u_max) && u_max > 0)) {
    throw InputError("command gate: u_max must be finite and > 0 (got " + std::to_string(u_max) +
                     " V)");
  }
  if (takeover_after <= Clock::duration::zero()) {
    throw InputError("command gate: the takeover time must be > 0");
  }
}

void CommandGate::SensorPublished(std::int64_t seq) {
  if (seq > newest_sensor_) newest_sensor_ = seq;
}

void CommandGate::Reset() {
  newest_sensor_ = -1;
  highest_taken_ = -1;
  counts_ = {};
  pairing_.Reset();
}

CommandVerdict CommandGate::Judge(const command_t& command, Clock::time_point now) {
  ++counts_.received;
  const std::int64_t seq = command.seq;
  if (command.sim_session != sim_session_) {
    ++counts_.for_other_sim;
    return CommandVerdict::kForOtherSim;
  }
  if (!pairing_.Admits(command.controller_session)) {
    ++counts_.unpaired;
    return CommandVerdict::kUnpaired;
  }
  if (!OutputsAreFinite(command)) {
    ++counts_.non_finite;
    return CommandVerdict::kNonFinite;
  }
  if (std::fabs(command.u) > u_max_) {
    ++counts_.out_of_range;
    return CommandVerdict::kOutOfRange;
  }
  if (seq < 0 || seq > newest_sensor_) {
    ++counts_.foreign;
    return CommandVerdict::kForeign;
  }
  if (seq < highest_taken_) {
    ++counts_.out_of_order;
    return CommandVerdict::kOutOfOrder;
  }
  if (seq == highest_taken_ || seq < newest_sensor_ - 1) {
    ++counts_.stale;
    return CommandVerdict::kStale;
  }
  highest_taken_ = seq;
  pairing_.Taken(command.controller_session, now);
  if (seq == newest_sensor_ - 1) {
    ++counts_.late;
    return CommandVerdict::kLate;
  }
  ++counts_.on_time;
  return CommandVerdict::kOnTime;
}

}  // namespace nhms
