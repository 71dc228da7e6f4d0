#include "nhms/control/cascade_controller.h"

#include <utility>

#include "nhms/control/op_count.h"

namespace nhms {

CascadeController::CascadeController(std::string name, const BacksteppingController& outer,
                                     const AdaptivePressureLoop& inner)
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
ControlOutput CascadeController::UpdateOn(const SensorSample& measured,
                                          const Reference& reference) {
  const SensorSample sensor = outer_.AtRest(measured);
  state_.t = sensor.t;
  state_.reference = reference;
  // The last command's saturation pauses the adaptation: the error it leaves is the valve's.
  const bool adapt = !inner_.saturated();
  const PressureLoopGainEstimator& estimate = inner_.estimator();
  outer_.ScheduleOn(estimate.bulk_ratio());
  const S p_l_desired = outer_.Update<S>(sensor, reference, adapt, &state_);
  // p_L = p_A - p_B is computed from the measurement: one subtraction of the law's.
  const S p_l = S(sensor.p_a) - S(sensor.p_b);
  const S v(sensor.v);
  inner_.Observe<S>(p_l, sensor.y, adapt);
  // k_v over K_v's ratio (theta_b / theta_q): the voltage the load flow A v needs.
  const double k_v = inner_.velocity_feedforward() * estimate.bulk_ratio() / estimate.gain_ratio();
  const S u = inner_.Command<S>(p_l_desired, p_l, k_v * v, outer_.rest_hold());
  state_.u = ValueOf(u);
  return {state_.u, ValueOf(p_l_desired)};
}

}  // namespace nhms
