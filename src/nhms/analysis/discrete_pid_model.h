#pragma once
// PressurePid (src/nhms/control/pressure_pid.*) as the discrete linear system it is away from its
// clamp: input the error e_k = p_Ld,k - p_L,k (Pa), output the voltage u_k (V) held over
// [t_k, t_k+1). The velocity feedforward is left out: the analysis holds the load's velocity.
//
// With the state x_k = [I_{k-1}, D_{k-1}, e_{k-1}] (integral, filtered derivative, last error):
//   I_k = I_{k-1} + K_I T e_k                                 (the increment of the same sample)
//   D_k = (tau D_{k-1} + K_D (e_k - e_{k-1})) / (tau + T)     (backward Euler)
//   u_k = K_P e_k + I_k + D_k

#include <complex>

#include <Eigen/Dense>

#include "nhms/control/pressure_pid.h"

namespace nhms {

struct DiscretePidModel {
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  Eigen::RowVector3d c;
  double d = 0;

  // `scale` multiplies K_P, K_I and K_D together (what a gain margin measures).
  static DiscretePidModel Of(const PressurePidGains& gains, double period_s, double scale = 1);
  // C(z) at z = exp(j w T), V/Pa.
  std::complex<double> Response(double omega_rad_s, double period_s) const;
};

}  // namespace nhms
