#pragma once
// Trajectory initialisation (docs/control.md): the raw reference through a 12th-order analog Bessel
// low-pass (phase-normalised, 150 rad/s), discretised exactly over the control period with the
// raw reference held. y_r and its derivatives up to the 11th are linear outputs of the filter
// state (relative degree 12); the controllers use up to the 5th (bs2).

#include <array>

#include <Eigen/Dense>

#include "nhms/core/signals.h"

namespace nhms {

class BesselTrajectory {
 public:
  static constexpr int kOrder = 12;
  BesselTrajectory(double cutoff_rad_s, double period_s);

  Reference output() const;         // at the current sample, from the state
  void Step(double raw_reference);  // advances one period with the raw reference held
  void Reset();

  // |H(j w)| of the analog filter, for tests and documentation.
  double AnalogMagnitude(double omega_rad_s) const;

 private:
  using Matrix = Eigen::Matrix<double, kOrder, kOrder>;
  using Vector = Eigen::Matrix<double, kOrder, 1>;
  double cutoff_;                              // w0, rad/s
  std::array<double, kOrder + 1> polynomial_;  // denominator in s / w0, ascending powers
  Matrix a_, ad_;                              // continuous and discrete state matrices
  Vector b_, bd_, x_;                          // input vectors and state
  Eigen::Matrix<double, 3, kOrder> c_;         // rows: C, C A, C A^2
};

}  // namespace nhms
