#include "nhms/control/feedforward_cascade_controller.h"

#include <algorithm>
#include <utility>

#include "nhms/control/op_count.h"

namespace nhms {

FeedforwardCascadeController::FeedforwardCascadeController(
    std::string name, const BacksteppingController& outer, const AdaptivePressureLoop& inner,
    const ValveFlowInverse& valve, double feedforward_lead_s, const LoadMassEstimator& mass)
    : name_(std::move(name)),
      outer_(outer),
      inner_(inner),
      valve_(valve),
      mass_(mass),
      lead_(feedforward_lead_s) {
  Reset();
}

void FeedforwardCascadeController::Reset() {
  outer_.Reset();
  inner_.Reset();
  mass_.Reset();
  last_rate_ = 0;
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
ControlOutput FeedforwardCascadeController::UpdateOn(const SensorSample& measured,
                                                     const Reference& reference) {
  const SensorSample sensor = outer_.AtRest(measured);
  state_.t = sensor.t;
  state_.reference = reference;
  const S p_l = S(sensor.p_a) - S(sensor.p_b);
  // As CASC: the last command's saturation pauses the adaptation.
  const bool adapt = !inner_.saturated();
  const PressureLoopGainEstimator& estimate = inner_.estimator();
  mass_.Update<S>(S(sensor.y), S(sensor.v), p_l, adapt);
  outer_.ScheduleOn(estimate.bulk_ratio(), mass_.mass_ratio());
  const auto [p_l_desired, p_l_desired_rate] =
      outer_.UpdateWithRate<S>(sensor, reference, adapt, &state_);
  inner_.Observe<S>(p_l, sensor.y, adapt);
  // The flow needed a lead ahead, when the spool will have passed this command on: the velocity
  // along the reference's acceleration, dp_Ld/dt along its slope over the last period. Both are
  // the reference's, so the lead adds no feedback to the pressure loop (the measured
  // acceleration's does, and is unstable).
  const double rate_slope = (ValueOf(p_l_desired_rate) - last_rate_) / outer_.period();
  last_rate_ = ValueOf(p_l_desired_rate);
  const double lead = std::max(0.0, lead_ + estimate.lag());
  const S v = S(sensor.v) + lead * reference.ddy;
  const S p_l_rate = p_l_desired_rate + lead * rate_slope;
  // The inverse on the estimated valve and chambers: the compressibility flow over beta's ratio,
  // the voltage per flow over K_v's (theta_q / theta_b).
  const double gain = estimate.gain_ratio(), bulk = estimate.bulk_ratio();
  const S u_ff = (bulk / gain) * valve_.Voltage<S>(v, p_l_rate / bulk, p_l);
  const S u = inner_.Command<S>(p_l_desired, p_l, u_ff, outer_.rest_hold());
  state_.u = ValueOf(u);
  return {state_.u, ValueOf(p_l_desired)};
}

}  // namespace nhms
