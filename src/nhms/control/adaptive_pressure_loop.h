#pragma once
// The inner loop both cascades run (docs/control.md "Inner loop: the gain it knows"): the
// pressure PID, scaled by what the gain estimator has learnt of the loop (beta K_v, beta, the
// spool's lag), and the estimator fed with what the loop measures and commands.

#include "nhms/control/load_pressure_observer.h"
#include "nhms/control/pressure_loop_gain_estimator.h"
#include "nhms/control/pressure_pid.h"
#include "nhms/control/rest_hold.h"

namespace nhms {

class AdaptivePressureLoop {
 public:
  // `adaptation_stroke`: |y| (m) beyond which the estimate holds, as the outer loop's.
  AdaptivePressureLoop(const PressurePid& pid, const PressureLoopGainEstimator& estimator,
                       const LoadPressureObserver& observer, const PidNormalisation& normalisation,
                       double adaptation_stroke);

  void Reset();
  // The valve bypassed (--ideal-inner-loop): the estimates hold at their priors for good.
  void Bypass() { bypassed_ = true; }

  // At t_k, before the command: the measured p_L (Pa) and y (m); `adapt` false while the
  // last command saturated. The estimate also holds beyond the stroke and when bypassed. The
  // observer follows p_L on the estimator's chamber model.
  template <typename S>
  void Observe(const S& p_l, double y, bool adapt);
  // The voltage (V) for p_Ld from the PID scaled by the estimates, plus `u_ff` (V), K_I also by
  // the share the outer loop's `hold` gives it at rest, plus the overlap's step when `hold` says
  // so (docs/control.md "Quiet at rest"); settled at a still target the PID takes p_L from the
  // observer instead of `p_l`, the sensor. The estimator is told it.
  template <typename S>
  S Command(const S& p_l_desired, const S& p_l, const S& u_ff, const RestHold& hold);

  bool saturated() const { return pid_.saturated(); }  // the last command hit +-u_max
  double velocity_feedforward() const { return pid_.velocity_feedforward(); }  // k_v, V s/m
  const PressureLoopGainEstimator& estimator() const { return estimator_; }

 private:
  PressurePid pid_;
  PressureLoopGainEstimator estimator_;
  LoadPressureObserver observer_;
  bool was_settled_ = false;
  PidNormalisation normalisation_;
  double adaptation_stroke_;  // m
  bool bypassed_ = false;
  double last_command_ = 0;  // V, the last command less its overlap step
};

}  // namespace nhms
