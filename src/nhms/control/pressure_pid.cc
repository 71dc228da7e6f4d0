#include "nhms/control/pressure_pid.h"

#include <algorithm>
#include <cmath>

#include "nhms/control/anti_windup.h"
#include "nhms/control/op_count.h"

namespace nhms {

PidGainScale PidNormalisation::For(double gain_ratio, double lag_s) const {
  // Lowered with the gain in full; raised, K_P only by gain^-raise_exponent and K_I not at all:
  // below the hydraulic resonance (which falls with sqrt(beta)) the loop's gain is the load's,
  // not beta's, and a full raise there makes beta x0.5 (K_I) or M x0.5 with beta x0.5 (K_P)
  // oscillate.
  const double proportional = gain_ratio >= 1 ? gain_ratio : std::pow(gain_ratio, raise_exponent);
  const double lag = std::max(lag_s, 0.0);
  return {1 / (proportional * (1 + lag_proportional * lag)),
          1 / (std::max(gain_ratio, 1.0) * (1 + lag_integral * lag))};
}

PressurePid::PressurePid(const PressurePidGains& gains, double period_s)
    : gains_(gains), period_(period_s) {}

void PressurePid::Reset() {
  integral_ = derivative_ = last_error_ = 0.0;
  first_ = true;
  saturated_ = false;
}

double PressurePid::Update(double p_l_desired, double p_l, double velocity) {
  return UpdateScaled<double>(p_l_desired, p_l, gains_.velocity_feedforward * velocity, {});
}

template <typename S>
S PressurePid::UpdateScaled(const S& p_l_desired, const S& p_l, const S& u_ff,
                            const PidGainScale& scale) {
  const S e = p_l_desired - p_l;
  const double T = period_;
  // No derivative kick on the first sample: the error has no history yet.
  if (first_) last_error_ = ValueOf(e);
  first_ = false;
  // K_D s / (tau s + 1), backward Euler: stable for every tau >= 0.
  const double tau = gains_.derivative_filter;
  const S derivative =
      (tau * S(derivative_) + (scale.proportional * gains_.kd) * (e - last_error_)) / (tau + T);
  derivative_ = ValueOf(derivative);
  last_error_ = ValueOf(e);

  const S fixed = u_ff + (scale.proportional * gains_.kp) * e + derivative;
  const double u_max = gains_.u_max;
  const S integral =
      IntegrateWithinLimit<S>(integral_, (scale.integral * gains_.ki * T) * e, fixed, u_max);
  integral_ = ValueOf(integral);
  const S u = fixed + integral;
  saturated_ = u > u_max || u < -u_max;
  return std::clamp<S>(u, -u_max, u_max);
}

template double PressurePid::UpdateScaled(const double&, const double&, const double&,
                                          const PidGainScale&);
template CountingScalar PressurePid::UpdateScaled(const CountingScalar&, const CountingScalar&,
                                                  const CountingScalar&, const PidGainScale&);

}  // namespace nhms
