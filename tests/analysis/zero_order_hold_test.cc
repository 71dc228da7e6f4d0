#include "nhms/analysis/zero_order_hold.h"

#include <cmath>

#include <gtest/gtest.h>

namespace nhms::test {
namespace {

TEST(ZeroOrderHold, FirstOrderLagMatchesItsClosedForm) {
  // dx/dt = (K u - x) / tau: with u held, x_{k+1} = e^(-T/tau) x_k + K (1 - e^(-T/tau)) u_k.
  const double tau = 0.012, gain = 3.5, period = 0.005;
  Eigen::MatrixXd a(1, 1), b(1, 1);
  a << -1 / tau;
  b << gain / tau;
  const DiscreteSystem d = ZeroOrderHold(a, b, period);
  const double decay = std::exp(-period / tau);
  EXPECT_NEAR(d.a(0, 0), decay, 1e-14);
  EXPECT_NEAR(d.b(0, 0), gain * (1 - decay), 1e-14);
}

TEST(ZeroOrderHold, DoubleIntegratorIsExactThoughASingular) {
  // x'' = u: over T, x gains T^2/2 u and x' gains T u.
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const double period = 0.005;
  const DiscreteSystem d = ZeroOrderHold(a, b, period);
  EXPECT_NEAR(d.a(0, 1), period, 1e-16);
  EXPECT_NEAR(d.b(0, 0), period * period / 2, 1e-16);
  EXPECT_NEAR(d.b(1, 0), period, 1e-16);
}

TEST(ZeroOrderHold, LightlyDampedSecondOrderMatchesFineIntegration) {
  // The spool's lag, 503 rad/s and zeta 0.7, against 1e5 RK4 steps over the period.
  const double w = 502.655, zeta = 0.7, period = 0.005;
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, -w * w, -2 * zeta * w;
  b << 0, w * w;
  const DiscreteSystem d = ZeroOrderHold(a, b, period);
  Eigen::Vector2d x(0.3, -20);
  const double u = 0.7;
  const Eigen::Vector2d exact = d.a * x + d.b * u;
  const int steps = 100000;
  const double h = period / steps;
  const auto f = [&](const Eigen::Vector2d& s) -> Eigen::Vector2d { return a * s + b * u; };
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector2d k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2),
                          k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_NEAR(exact(0), x(0), 1e-12);
  EXPECT_NEAR(exact(1), x(1), 1e-9);
}

}  // namespace
}  // namespace nhms::test
