#include "nhms/analysis/pressure_loop_model.h"

#include <cmath>

#include "nhms/analysis/zero_order_hold.h"

namespace nhms {
namespace {

// A mode whose shape moves p_L by less than this (in the scaled states below) is one p_L does
// not see: the mean chamber pressure at a symmetric point, barely damped with the lands just
// open.
constexpr double kUnobservable = 1e-6;

}  // namespace

PressureLoopModel::PressureLoopModel(const LinearPressurePlant& plant, double period_s,
                                     const DiscretePidModel& pid,
                                     const ValveInverseFeedforward::Linear& feedforward)
    : c_(plant.c), period_(period_s), pid_(pid), feedforward_(feedforward) {
  const DiscreteSystem held = ZeroOrderHold(plant.a, plant.b, period_s);
  a_ = held.a;
  b_ = held.b;
}

double PressureLoopModel::nyquist() const { return M_PI / period_; }

std::complex<double> PressureLoopModel::Plant(double omega) const {
  const std::complex<double> z = std::polar(1.0, omega * period_);
  const Eigen::Matrix4cd resolvent =
      z * Eigen::Matrix4cd::Identity() - a_.cast<std::complex<double>>();
  const Eigen::Vector4cd x = resolvent.partialPivLu().solve(b_.cast<std::complex<double>>());
  return (c_.cast<std::complex<double>>() * x)(0);
}

std::complex<double> PressureLoopModel::OpenLoop(double omega) const {
  return Plant(omega) * (pid_.Response(omega, period_) - feedforward_.pressure_gain);
}

std::complex<double> PressureLoopModel::ClosedLoop(double omega) const {
  const std::complex<double> forward =
      pid_.Response(omega, period_) + std::complex<double>(0, omega) * feedforward_.rate_gain;
  return Plant(omega) * forward / (1.0 + OpenLoop(omega));
}

// State [x (valve and chambers), xi (PID)]; input p_Ld.
Eigen::MatrixXd PressureLoopModel::ClosedLoopMatrix() const {
  Eigen::MatrixXd m(7, 7);
  const double feedback = -pid_.d + feedforward_.pressure_gain;  // u per p_L within the sample
  m.topLeftCorner<4, 4>() = a_ + b_ * feedback * c_;
  m.topRightCorner<4, 3>() = b_ * pid_.c;
  m.bottomLeftCorner<3, 4>() = -pid_.b * c_;
  m.bottomRightCorner<3, 3>() = pid_.a;
  return m;
}

double PressureLoopModel::SpectralRadius() const {
  // In states of comparable size (spool 1, spool rate 1e3 1/s, pressures and the last error
  // 1e6 Pa, the PID's voltages 1 V), so that "p_L does not see this mode" is a relative test.
  Eigen::VectorXd size(7);
  size << 1, 1e3, 1e6, 1e6, 1, 1, 1e6;
  const Eigen::MatrixXd scaled =
      size.cwiseInverse().asDiagonal() * ClosedLoopMatrix() * size.asDiagonal();
  Eigen::RowVectorXd output = Eigen::RowVectorXd::Zero(7);
  output.head<4>() = c_.cwiseProduct(size.head<4>().transpose()) / 1e6;
  const Eigen::EigenSolver<Eigen::MatrixXd> modes(scaled);
  double radius = 0;
  for (int i = 0; i < 7; ++i) {
    const Eigen::VectorXcd shape = modes.eigenvectors().col(i).normalized();
    if (std::abs((output.cast<std::complex<double>>() * shape)(0)) < kUnobservable) continue;
    radius = std::max(radius, std::abs(modes.eigenvalues()(i)));
  }
  return radius;
}

std::vector<double> PressureLoopModel::StepResponse(double step, int n) const {
  const Eigen::MatrixXd m = ClosedLoopMatrix();
  Eigen::VectorXd input(7);
  input << b_ * pid_.d, pid_.b;
  Eigen::VectorXd state = Eigen::VectorXd::Zero(7);
  std::vector<double> p_l;
  for (int k = 0; k <= n; ++k) {
    p_l.push_back((c_ * state.head<4>())(0));
    state = m * state + input * step;
  }
  return p_l;
}

}  // namespace nhms
