#include "nhms/control/trajectory.h"

#include <cmath>
#include <complex>

#include <unsupported/Eigen/MatrixFunctions>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

constexpr int kN = BesselTrajectory::kOrder;

// Coefficients p_0..p_n (ascending powers of s / w0) of the phase-normalised Bessel denominator:
// the reverse Bessel polynomial theta_n(c s) / c^n with c = theta_n(0)^(1/n), so that both the
// leading and the constant coefficient are 1 (scipy besselap(norm='phase'), MATLAB besself).
// theta_n has a_k = (2n - k)! / (2^(n-k) k! (n-k)!); a_{k-1} / a_k = (2n-k+1) k / (2 (n-k+1)).
std::array<double, kN + 1> PhaseNormalisedBesselPolynomial() {
  std::array<double, kN + 1> a{};
  a[kN] = 1.0;
  for (int k = kN; k >= 1; --k) {
    a[k - 1] = a[k] * (2.0 * kN - k + 1) * k / (2.0 * (kN - k + 1));
  }
  const double c = std::pow(a[0], 1.0 / kN);
  std::array<double, kN + 1> p{};
  for (int k = 0; k <= kN; ++k) p[k] = a[k] * std::pow(c, k - kN);
  return p;
}

}  // namespace

BesselTrajectory::BesselTrajectory(double cutoff_rad_s, double period_s)
    : cutoff_(cutoff_rad_s), polynomial_(PhaseNormalisedBesselPolynomial()) {
  if (!(std::isfinite(cutoff_rad_s) && cutoff_rad_s > 0)) {
    throw InputError("Bessel trajectory: cutoff must be finite and > 0 rad/s");
  }
  if (!(std::isfinite(period_s) && period_s > 0)) {
    throw InputError("Bessel trajectory: period must be finite and > 0 s");
  }
  // Companion form in scaled derivatives: x_i = (d/dt)^(i-1) y_r / w0^(i-1). In the time
  // tau = w0 t the filter is 1 / P(d/dtau) with coefficients of order 1..1e2, so A = w0 A_tau
  // stays well scaled (the plain companion form in t would carry w0^12 ~ 1e26).
  a_.setZero();
  for (int i = 0; i + 1 < kN; ++i) a_(i, i + 1) = cutoff_;
  for (int k = 0; k < kN; ++k) a_(kN - 1, k) = -cutoff_ * polynomial_[k];
  b_.setZero();
  b_(kN - 1) = cutoff_;
  c_.setZero();
  c_(0, 0) = 1.0;                // y_r
  c_(1, 1) = cutoff_;            // dy_r/dt = C A x
  c_(2, 2) = cutoff_ * cutoff_;  // d2y_r/dt2 = C A^2 x

  // Exact discretisation with the input held: exp([[A, B], [0, 0]] T) = [[Ad, Bd], [0, 1]].
  Eigen::Matrix<double, kN + 1, kN + 1> augmented = Eigen::Matrix<double, kN + 1, kN + 1>::Zero();
  augmented.topLeftCorner<kN, kN>() = a_ * period_s;
  augmented.topRightCorner<kN, 1>() = b_ * period_s;
  const Eigen::Matrix<double, kN + 1, kN + 1> transition = augmented.exp();
  ad_ = transition.topLeftCorner<kN, kN>();
  bd_ = transition.topRightCorner<kN, 1>();
  Reset();
}

Reference BesselTrajectory::output() const {
  const Eigen::Vector3d out = c_ * x_;
  // In the scaled companion form d^j y_r / dt^j = w0^j x_j exactly (j < 12).
  const double w = cutoff_;
  return {out(0),
          out(1),
          out(2),
          {w * w * w * x_(3), w * w * w * w * x_(4), w * w * w * w * w * x_(5)}};
}

void BesselTrajectory::Step(double raw_reference) { x_ = ad_ * x_ + bd_ * raw_reference; }

void BesselTrajectory::Reset() { x_.setZero(); }

double BesselTrajectory::AnalogMagnitude(double omega_rad_s) const {
  const std::complex<double> s(0.0, omega_rad_s / cutoff_);
  std::complex<double> denominator = 0.0;
  for (int k = kN; k >= 0; --k) denominator = denominator * s + polynomial_[k];
  return 1.0 / std::abs(denominator);
}

}  // namespace nhms
