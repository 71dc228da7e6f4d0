#include "nhms/control/pi_position_controller.h"

#include <algorithm>

#include "nhms/control/anti_windup.h"
#include "nhms/control/op_count.h"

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

ControlOutput PiPositionController::Update(const SensorSample& sensor, const Reference& reference) {
  return UpdateOn<double>(sensor, reference);
}

ControlOutput PiPositionController::CountedUpdate(const SensorSample& sensor,
                                                  const Reference& reference) {
  return UpdateOn<CountingScalar>(sensor, reference);
}

template <typename S>
ControlOutput PiPositionController::UpdateOn(const SensorSample& sensor,
                                             const Reference& reference) {
  const S e = S(reference.y) - S(sensor.y);
  const double u_max = gains_.u_max;
  const S integral =
      IntegrateWithinLimit<S>(integral_, gains_.ki * period_ * e, gains_.kp * e, u_max);
  integral_ = ValueOf(integral);

  state_.t = sensor.t;
  state_.reference = reference;
  state_.z1 = ValueOf(-e);
  state_.u = ValueOf(std::clamp<S>(gains_.kp * e + integral, -u_max, u_max));
  return {state_.u, 0.0};
}

}  // namespace nhms
