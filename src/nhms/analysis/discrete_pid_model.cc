#include "nhms/analysis/discrete_pid_model.h"

namespace nhms {

DiscretePidModel DiscretePidModel::Of(const PressurePidGains& gains, double period_s,
                                      double scale) {
  const double T = period_s;
  const double tau = gains.derivative_filter;
  const double filter_pole = tau / (tau + T);                   // D_{k-1}'s weight in D_k
  const double derivative_gain = scale * gains.kd / (tau + T);  // e_k's (and -e_{k-1}'s) in D_k
  const double integral_step = scale * gains.ki * T;
  DiscretePidModel m;
  m.a << 1, 0, 0, 0, filter_pole, -derivative_gain, 0, 0, 0;
  m.b << integral_step, derivative_gain, 1;
  m.c << 1, filter_pole, -derivative_gain;
  m.d = scale * gains.kp + integral_step + derivative_gain;
  return m;
}

std::complex<double> DiscretePidModel::Response(double omega_rad_s, double period_s) const {
  const std::complex<double> z = std::polar(1.0, omega_rad_s * period_s);
  const Eigen::Matrix3cd resolvent =
      z * Eigen::Matrix3cd::Identity() - a.cast<std::complex<double>>();
  const Eigen::Vector3cd x = resolvent.partialPivLu().solve(b.cast<std::complex<double>>());
  return (c.cast<std::complex<double>>() * x)(0) + d;
}

}  // namespace nhms
