#include "nhms/control/feedforward_cascade_controller.h"

#include <utility>

#include "nhms/control/op_count.h"

namespace nhms {

FeedforwardCascadeController::FeedforwardCascadeController(std::string name,
                                                           const BacksteppingController& outer,
                                                           const PressurePid& inner,
                                                           const ValveFlowInverse& valve)
    : name_(std::move(name)), outer_(outer), inner_(inner), valve_(valve) {
  Reset();
}

void FeedforwardCascadeController::Reset() {
  outer_.Reset();
  inner_.Reset();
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
  const auto [p_l_desired, p_l_desired_rate] =
      outer_.UpdateWithRate<S>(sensor, reference, !inner_.saturated(), &state_);
  const S u_ff = valve_.Voltage<S>(S(sensor.v), p_l_desired_rate, p_l);
  state_.u = ValueOf(inner_.UpdateWithFeedforward(p_l_desired, p_l, u_ff));
  return {state_.u, ValueOf(p_l_desired)};
}

}  // namespace nhms
