#include "nodes/command_gate.h"

#include <cmath>
#include <string>

#include "core/errors.h"

namespace nhms {

CommandGate::CommandGate(double u_max) : u_max_(u_max) {
  if (!(std::isfinite(u_max) && u_max > 0)) {
    throw InputError("command gate: u_max must be finite and > 0 (got " + std::to_string(u_max) +
                     " V)");
  }
}

void CommandGate::SensorPublished(std::int64_t seq) {
  if (seq > newest_sensor_) newest_sensor_ = seq;
}

void CommandGate::Reset() {
  newest_sensor_ = -1;
  highest_taken_ = -1;
  counts_ = {};
}

CommandVerdict CommandGate::Judge(const command_t& command) {
  ++counts_.received;
  const std::int64_t seq = command.seq;
  if (!std::isfinite(command.u) || !std::isfinite(command.p_l_desired)) {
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
  if (seq == newest_sensor_ - 1) {
    ++counts_.late;
    return CommandVerdict::kLate;
  }
  ++counts_.on_time;
  return CommandVerdict::kOnTime;
}

}  // namespace nhms
