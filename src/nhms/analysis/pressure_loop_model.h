#pragma once
// The sampled pressure loop, linear about an operating point: the valve and chambers discretised
// exactly for the voltage held over each control period (the command computed from the sample at
// t_k acts over [t_k, t_k+1), docs/control.md "Timing"), the PID as implemented, and optionally
// casc-ff's feedforward (dp_Ld/dt exact at t_k, and its feedback of the measured p_L).
//
//   u_k = C(z) (p_Ld - p_L)_k + rate_gain dp_Ld/dt(t_k) + pressure_gain p_L,k
//   open loop (broken at the valve input):  L = P (C - pressure_gain)
//   closed loop:  p_L / p_Ld = P (C + rate_gain j w) / (1 + L)

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "nhms/analysis/discrete_pid_model.h"
#include "nhms/analysis/pressure_plant_linearisation.h"
#include "nhms/analysis/valve_inverse_feedforward.h"

namespace nhms {

class PressureLoopModel {
 public:
  // feedforward all zero: the PID alone.
  PressureLoopModel(const LinearPressurePlant& plant, double period_s, const DiscretePidModel& pid,
                    const ValveInverseFeedforward::Linear& feedforward = {});

  double period() const { return period_; }
  double nyquist() const;                               // pi / T, rad/s
  std::complex<double> Plant(double omega) const;       // p_L / u, Pa/V
  std::complex<double> OpenLoop(double omega) const;    // L, dimensionless
  std::complex<double> ClosedLoop(double omega) const;  // p_L / p_Ld
  // The largest |pole| of the closed loop among the modes p_L sees (stable below 1).
  double SpectralRadius() const;
  // p_L - p_L0 at t_0 .. t_n for p_Ld stepped by `step` Pa at t_0 (dp_Ld/dt = 0 after it), Pa.
  std::vector<double> StepResponse(double step, int n) const;

 private:
  Eigen::MatrixXd ClosedLoopMatrix() const;
  Eigen::Matrix4d a_;
  Eigen::Vector4d b_;
  Eigen::RowVector4d c_;
  double period_;
  DiscretePidModel pid_;
  ValveInverseFeedforward::Linear feedforward_;
};

}  // namespace nhms
