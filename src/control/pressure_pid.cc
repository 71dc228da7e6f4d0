#include "control/pressure_pid.h"

#include <algorithm>

#include "control/anti_windup.h"

namespace nhms {

PressurePid::PressurePid(const PressurePidGains& gains, double period_s)
    : gains_(gains), period_(period_s) {}

void PressurePid::Reset() {
  integral_ = derivative_ = last_error_ = 0.0;
  first_ = true;
  saturated_ = false;
}

double PressurePid::Update(double p_l_desired, double p_l, double velocity) {
  const double e = p_l_desired - p_l;
  const double T = period_;
  // No derivative kick on the first sample: the error has no history yet.
  if (first_) last_error_ = e;
  first_ = false;
  // K_D s / (tau s + 1), backward Euler: stable for every tau >= 0.
  const double tau = gains_.derivative_filter;
  derivative_ = (tau * derivative_ + gains_.kd * (e - last_error_)) / (tau + T);
  last_error_ = e;

  const double fixed = gains_.velocity_feedforward * velocity + gains_.kp * e + derivative_;
  const double u_max = gains_.u_max;
  integral_ = IntegrateWithinLimit(integral_, gains_.ki * T * e, fixed, u_max);
  const double u = fixed + integral_;
  saturated_ = u > u_max || u < -u_max;
  return std::clamp(u, -u_max, u_max);
}

}  // namespace nhms
