#include "nhms/control/adaptive_pressure_loop.h"

#include <algorithm>
#include <cmath>

#include "nhms/control/op_count.h"

namespace nhms {

AdaptivePressureLoop::AdaptivePressureLoop(const PressurePid& pid,
                                           const PressureLoopGainEstimator& estimator,
                                           const LoadPressureObserver& observer,
                                           const PidNormalisation& normalisation,
                                           double adaptation_stroke)
    : pid_(pid),
      estimator_(estimator),
      observer_(observer),
      normalisation_(normalisation),
      adaptation_stroke_(adaptation_stroke) {}

void AdaptivePressureLoop::Reset() {
  pid_.Reset();
  estimator_.Reset();
  observer_.Reset();
  last_command_ = 0;
  was_settled_ = false;
}

template <typename S>
void AdaptivePressureLoop::Observe(const S& p_l, double y, bool adapt) {
  estimator_.Observe<S>(p_l, S(y), adapt && !bypassed_ && std::fabs(y) <= adaptation_stroke_);
  observer_.Update<S>(p_l, S(estimator_.predicted_rise()));
}

template <typename S>
S AdaptivePressureLoop::Command(const S& p_l_desired, const S& p_l_measured, const S& u_ff,
                                const RestHold& hold) {
  // Settled at a still target the PID takes the observer's p_L, restarted from the sensor: what
  // the model missed while the load moved is not the rest's.
  if (hold.settled() && !was_settled_) observer_.Restart(ValueOf(p_l_measured));
  was_settled_ = hold.settled();
  const S p_l = hold.settled() ? S(observer_.estimate()) : p_l_measured;
  // The PID over the loop's gain beta K_v, so every plant sees the nominal crossover, and lower
  // for a spool that lags the model's.
  PidGainScale scale = normalisation_.For(estimator_.gain_ratio(), estimator_.lag());
  scale.integral *= hold.integral_share();
  // The step is what is left of the overlap to the last command (none for a command at or past
  // its edge, as when a held load needs flow against the leakage), in the direction of the
  // pressure error, blended in over overlap_blend.
  S step(0.0);
  if (hold.steps_overlap()) {
    using std::tanh;
    const RestHoldSettings& h = hold.settings();
    const double left = std::max(0.0, h.overlap_step - std::fabs(last_command_));
    step = left * tanh((p_l_desired - p_l) / h.overlap_blend);
  }
  const S u = pid_.UpdateScaled<S>(p_l_desired, p_l, u_ff + step, scale);
  last_command_ = ValueOf(u - step);
  estimator_.Command<S>(u, p_l);
  return u;
}

template void AdaptivePressureLoop::Observe<double>(const double&, double, bool);
template void AdaptivePressureLoop::Observe<CountingScalar>(const CountingScalar&, double, bool);
template double AdaptivePressureLoop::Command<double>(const double&, const double&, const double&,
                                                      const RestHold&);
template CountingScalar AdaptivePressureLoop::Command<CountingScalar>(const CountingScalar&,
                                                                      const CountingScalar&,
                                                                      const CountingScalar&,
                                                                      const RestHold&);

}  // namespace nhms
