#include "nhms/control/cascade_controller.h"

#include <utility>

#include "nhms/control/op_count.h"

namespace nhms {

CascadeController::CascadeController(std::string name, const BacksteppingController& outer,
                                     const PressurePid& inner)
    : name_(std::move(name)), outer_(outer), inner_(inner) {
  Reset();
}

void CascadeController::Reset() {
  outer_.Reset();
  inner_.Reset();
  state_ = ControllerState{};
}

ControlOutput CascadeController::Update(const SensorSample& sensor, const Reference& reference) {
  return UpdateOn<double>(sensor, reference);
}

ControlOutput CascadeController::CountedUpdate(const SensorSample& sensor,
                                               const Reference& reference) {
  return UpdateOn<CountingScalar>(sensor, reference);
}

template <typename S>
ControlOutput CascadeController::UpdateOn(const SensorSample& sensor, const Reference& reference) {
  state_.t = sensor.t;
  state_.reference = reference;
  // The last command's saturation pauses the adaptation: the error it leaves is the valve's.
  const S p_l_desired = outer_.Update<S>(sensor, reference, !inner_.saturated(), &state_);
  // p_L = p_A - p_B is computed from the measurement: one subtraction of the law's.
  state_.u = ValueOf(inner_.Update(p_l_desired, S(sensor.p_a) - S(sensor.p_b), S(sensor.v)));
  return {state_.u, ValueOf(p_l_desired)};
}

}  // namespace nhms
