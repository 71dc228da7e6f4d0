#include "nhms/control/cascade_controller.h"

#include <cmath>
#include <utility>

#include "nhms/control/op_count.h"

namespace nhms {

CascadeController::CascadeController(std::string name, const BacksteppingController& outer,
                                     const PressurePid& inner,
                                     const PressureLoopGainEstimator& gain,
                                     const PidNormalisation& normalisation,
                                     double adaptation_stroke)
    : name_(std::move(name)),
      outer_(outer),
      inner_(inner),
      gain_(gain),
      normalisation_(normalisation),
      adaptation_stroke_(adaptation_stroke) {
  Reset();
}

void CascadeController::Reset() {
  outer_.Reset();
  inner_.Reset();
  gain_.Reset();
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
  const bool adapt = !inner_.saturated();
  outer_.ScheduleOn(gain_.bulk_ratio());
  const S p_l_desired = outer_.Update<S>(sensor, reference, adapt, &state_);
  // p_L = p_A - p_B is computed from the measurement: one subtraction of the law's.
  const S p_l = S(sensor.p_a) - S(sensor.p_b);
  const S v(sensor.v);
  gain_.Observe<S>(p_l, S(sensor.y),
                   adapt && !inner_loop_bypassed_ && std::fabs(sensor.y) <= adaptation_stroke_);
  // The PID over the loop's gain beta K_v, so every plant sees the nominal crossover, and lower
  // for a spool that lags the model's; k_v over K_v's ratio.
  const double gain = gain_.gain_ratio();
  const PidGainScale scale = normalisation_.For(gain, gain_.lag());
  const double k_v = inner_.velocity_feedforward() * gain_.bulk_ratio() / gain;
  const S u = inner_.UpdateScaled<S>(p_l_desired, p_l, k_v * v, scale);
  gain_.Command<S>(u, p_l);
  state_.u = ValueOf(u);
  return {state_.u, ValueOf(p_l_desired)};
}

}  // namespace nhms
