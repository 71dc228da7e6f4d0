#include "nhms/control/feedforward_cascade_controller.h"

#include <cmath>
#include <utility>

#include "nhms/control/op_count.h"

namespace nhms {

FeedforwardCascadeController::FeedforwardCascadeController(std::string name,
                                                           const BacksteppingController& outer,
                                                           const PressurePid& inner,
                                                           const ValveFlowInverse& valve,
                                                           const PressureLoopGainEstimator& gain,
                                                           const PidNormalisation& normalisation,
                                                           double adaptation_stroke)
    : name_(std::move(name)),
      outer_(outer),
      inner_(inner),
      valve_(valve),
      gain_(gain),
      normalisation_(normalisation),
      adaptation_stroke_(adaptation_stroke) {
  Reset();
}

void FeedforwardCascadeController::Reset() {
  outer_.Reset();
  inner_.Reset();
  gain_.Reset();
  state_ = ControllerState{};
}

ControlOutput FeedforwardCascadeController::Update(const SensorSample& sensor,
                                                   const Reference& reference) {
  return UpdateOn<double>(sensor, reference);
}

ControlOutput FeedforwardCascadeController::CountedUpdate(const SensorSample& sensor,
                                                          const Reference& reference) {
  return UpdateOn<CountingScalar>(sensor, reference);
}

template <typename S>
ControlOutput FeedforwardCascadeController::UpdateOn(const SensorSample& sensor,
                                                     const Reference& reference) {
  state_.t = sensor.t;
  state_.reference = reference;
  const S p_l = S(sensor.p_a) - S(sensor.p_b);
  // As CASC: the last command's saturation pauses the adaptation.
  const bool adapt = !inner_.saturated();
  outer_.ScheduleOn(gain_.bulk_ratio());
  const auto [p_l_desired, p_l_desired_rate] =
      outer_.UpdateWithRate<S>(sensor, reference, adapt, &state_);
  gain_.Observe<S>(p_l, S(sensor.y),
                   adapt && !inner_loop_bypassed_ && std::fabs(sensor.y) <= adaptation_stroke_);
  // The inverse on the estimated valve and chambers: the compressibility flow over beta's ratio,
  // the voltage per flow over K_v's (theta_q / theta_b).
  const double gain = gain_.gain_ratio(), bulk = gain_.bulk_ratio();
  const S u_ff = (bulk / gain) * valve_.Voltage<S>(S(sensor.v), p_l_desired_rate / bulk, p_l);
  const S u =
      inner_.UpdateScaled<S>(p_l_desired, p_l, u_ff, normalisation_.For(gain, gain_.lag()));
  gain_.Command<S>(u, p_l);
  state_.u = ValueOf(u);
  return {state_.u, ValueOf(p_l_desired)};
}

}  // namespace nhms
