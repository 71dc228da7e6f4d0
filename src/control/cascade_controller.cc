#include "control/cascade_controller.h"

#include <utility>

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
  state_.t = sensor.t;
  state_.reference = reference;
  // The last command's saturation pauses the adaptation: the error it leaves is the valve's.
  const double p_l_desired = outer_.Update(sensor, reference, !inner_.saturated(), &state_);
  state_.u = inner_.Update(p_l_desired, sensor.load_pressure(), sensor.v);
  return {state_.u, p_l_desired};
}

}  // namespace nhms
