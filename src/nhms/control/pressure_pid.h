#pragma once
// The inner loop of CASC (seed Fig. 2): a PID on the load pressure, e = p_Ld - p_L, with a
// filtered derivative, conditional integration against windup and the output clamped to
// +-u_max. Deviation from the seed, measured in config/controllers.yaml: a velocity feedforward
// u_ff = k_v v, the valve voltage whose flow matches the load flow A v, because a PID sampled
// at 200 Hz cannot be fast against that flow on its own.

#include "nhms/control/op_count.h"

namespace nhms {

// Factors on the PID's gains for one update (casc: from the pressure loop's estimated gain,
// docs/control.md "Inner loop: the gain it knows"): K_P and K_D times `proportional`, K_I
// times `integral`.
struct PidGainScale {
  double proportional = 1;
  double integral = 1;
};

// How casc's PID follows the pressure loop's estimated gain theta_q and lag (docs/control.md
// "Inner loop: the gain it knows"): K_P, K_D / (g (1 + lag_proportional lag)) with g = theta_q
// for theta_q >= 1 and theta_q^raise_exponent below; K_I / (max(theta_q, 1) (1 + lag_integral
// lag)). The lag in s, counted from 0 up (a spool faster than the model's raises
// nothing).
struct PidNormalisation {
  double raise_exponent = 1;    // of theta_q < 1 in K_P's raise
  double lag_proportional = 0;  // 1/s, per second of lag
  double lag_integral = 0;      // 1/s

  PidGainScale For(double gain_ratio, double lag_s) const;
};

struct PressurePidGains {
  double kp = 0;                    // V/Pa
  double ki = 0;                    // V/(Pa s)
  double kd = 0;                    // V s/Pa
  double derivative_filter = 0;     // s, time constant of the derivative's first-order low-pass
  double velocity_feedforward = 0;  // k_v, V s/m
  double u_max = 0;                 // V
};

class PressurePid {
 public:
  PressurePid(const PressurePidGains& gains, double period_s);

  // One period: the voltage held over [t_k, t_k+1), within +-u_max, with k_v v ahead of the PID
  // at the config's gains.
  double Update(double p_l_desired, double p_l, double velocity);
  // The PID with u_ff ahead of it and its gains scaled by `scale` for this update; the integral
  // keeps what it has summed (V), so a moving scale moves u smoothly.
  template <typename S>
  S UpdateScaled(const S& p_l_desired, const S& p_l, const S& u_ff, const PidGainScale& scale);
  void Reset();

  double velocity_feedforward() const { return gains_.velocity_feedforward; }  // k_v, V s/m
  double integral() const { return integral_; }                                // V
  bool saturated() const { return saturated_; }

 private:
  PressurePidGains gains_;
  double period_;
  double integral_ = 0;    // V
  double derivative_ = 0;  // V, filtered K_D de/dt
  double last_error_ = 0;  // Pa
  bool first_ = true;
  bool saturated_ = false;
};

}  // namespace nhms
