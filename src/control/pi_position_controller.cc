#include "control/pi_position_controller.h"

#include <algorithm>

#include "control/anti_windup.h"

namespace nhms {

PiPositionController::PiPositionController(const PiGains& gains, double period_s)
    : gains_(gains), period_(period_s) {}

const std::string& PiPositionController::name() const {
  static const std::string kName = "pi";
  return kName;
}

void PiPositionController::Reset() {
  integral_ = 0.0;
  state_ = ControllerState{};
}

ControlOutput PiPositionController::Update(const SensorSample& sensor,
                                           const Reference& reference) {
  const double e = reference.y - sensor.y;
  const double u_max = gains_.u_max;
  integral_ = IntegrateWithinLimit(integral_, gains_.ki * period_ * e, gains_.kp * e, u_max);

  state_.t = sensor.t;
  state_.reference = reference;
  state_.z1 = -e;
  state_.u = std::clamp(gains_.kp * e + integral_, -u_max, u_max);
  return {state_.u, 0.0};
}

}  // namespace nhms
