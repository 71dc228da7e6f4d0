#include "nhms/control/full_backstepping_controller.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "nhms/control/controller_config.h"
#include "nhms/control/full_backstepping_law.h"
#include "nhms/control/trajectory.h"

namespace nhms {
namespace {

constexpr double kPi = 3.14159265358979323846;

FullBacksteppingSettings Shipped(double period) {
  ControllerConfig c =
      LoadControllerConfig(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
  c.bs2.period = period;
  return c.bs2;
}

// The design model of docs/bs2.md with theta = k/M as its one uncertain parameter,
// p(x) the controller's constants: x' = f(x, u).
using State = std::array<double, 5>;
State DesignModelRate(const FullBacksteppingParameters& p, double theta, const State& x, double u) {
  const double q = p.k_v * x[3] * std::sqrt((p.p_s - std::tanh(x[3] / p.eps) * x[2]) / 2);
  return {x[1], -theta * x[0] - p.a * x[1] + p.b * x[2], p.h * (q - p.area * x[1] - p.c_l * x[2]),
          x[4], p.omega * p.omega * (u / p.u_max - x[3]) - 2 * p.zeta * p.omega * x[4]};
}

// A state and reference away from every special point (x_v != 0, theta_hat off the prior).
struct Point {
  double x[5] = {2e-3, 0.03, 8e5, 0.12, 4.0};
  double r[7] = {1.5e-3, 0.02, 0.8, -40, 3e3, -2e5, 1e7};  // y_r .. d^6 y_r / dt^6
  double theta = 1500;
};

TEST(FullBacksteppingController, DerivativeTermsMatchFiniteDifferences) {
  const FullBacksteppingParameters p = Shipped(1e-3).law;
  const Point at;
  const FullBacksteppingDerivativeTerms<double> d = FullBacksteppingDerivatives<double>(
      p, at.x, *reinterpret_cast<const double(*)[6]>(at.r), at.theta);
  const State x0{at.x[0], at.x[1], at.x[2], at.x[3], at.x[4]};
  const State f = DesignModelRate(p, at.theta, x0, 0.0);  // x5' does not enter alpha_1..4
  // alpha_k along the model (theta_hat held) and along theta_hat, central differences.
  const auto alpha = [&](double dt, double dtheta) {
    double x[5], r[6];
    for (int i = 0; i < 5; ++i) x[i] = at.x[i] + dt * f[i];
    for (int j = 0; j < 6; ++j) r[j] = at.r[j] + dt * at.r[j + 1];
    return FullBacksteppingLaw<double>(p, x, r, at.theta + dtheta);
  };
  const double h = 1e-7, ht = 1e-3 * at.theta;
  const FullBacksteppingTerms<double> plus = alpha(h, 0), minus = alpha(-h, 0);
  const FullBacksteppingTerms<double> up = alpha(0, ht), down = alpha(0, -ht);
  for (int k = 0; k < 4; ++k) {
    const double fd = (plus.alpha[k] - minus.alpha[k]) / (2 * h);
    EXPECT_NEAR(d.d_alpha[k], fd, 1e-5 * std::fabs(fd) + 1e-12) << "D(alpha_" << k + 1 << ")";
    const double fd_theta = (up.alpha[k] - down.alpha[k]) / (2 * ht);
    EXPECT_NEAR(d.dtheta_alpha[k], fd_theta, 1e-5 * std::fabs(fd_theta) + 1e-12)
        << "d alpha_" << k + 1 << " / d theta_hat";
  }
  EXPECT_EQ(d.dtheta_alpha[0], 0.0);  // alpha_1 = dy_r - L1 z1 holds no estimate
  EXPECT_NE(d.dtheta_alpha[3], 0.0);
}

// Runs bs2 against its own design model (RK4 at 1/20 of a period, the spool in the plant the
// same linear one the controller propagates), 2 mm off at t = 0, on a filtered sine.
struct LyapunovRun {
  double v0 = 0, v_end = 0, growth = 0, dissipated = 0, z1_max_last = 0;
  double theta_end = 0;
};

LyapunovRun Closed(double period, double theta_true, double duration, double gain_factor,
                   double eps = 0) {
  FullBacksteppingSettings s = Shipped(period);
  if (eps > 0) s.law.eps = eps;
  s.law.gamma *= gain_factor;
  s.theta_box = Interval{};  // the true theta is inside every box this test could use
  FullBacksteppingController bs2(s);
  const FullBacksteppingParameters& p = s.law;
  BesselTrajectory trajectory(150.0, period);
  State x{0, 0, 0, 0, 0};
  LyapunovRun run;
  double last = 0, last_rate = 0;
  const long steps = std::lround(duration / period);
  for (long k = 0; k < steps; ++k) {
    const double t = k * period;
    SensorSample sensor;
    sensor.t = t;
    sensor.y = x[0];
    sensor.v = x[1];
    sensor.p_a = x[2];
    sensor.p_b = 0;
    const Reference ref = trajectory.output();
    const double theta_hat = bs2.theta_hat();
    EXPECT_NEAR(bs2.spool_position(), x[3], 1e-9) << "t = " << t;
    // The errors at t_k come from the law itself (the same x and reference).
    const double xs[5] = {x[0], x[1], x[2], x[3], x[4]};
    const double rs[6] = {ref.y, ref.dy, ref.ddy, ref.higher[0], ref.higher[1], ref.higher[2]};
    const FullBacksteppingTerms<double> law = FullBacksteppingLaw<double>(p, xs, rs, theta_hat);
    const double c[5] = {1, 1, p.c3, p.c4, p.c5}, l[5] = {p.l1, p.l2, p.l3, p.l4, p.l5};
    double v = (theta_true - theta_hat) * (theta_true - theta_hat) / (2 * p.gamma);
    double rate = 0;
    for (int i = 0; i < 5; ++i) {
      v += c[i] * law.z[i] * law.z[i] / 2;
      rate += c[i] * l[i] * law.z[i] * law.z[i];
    }
    if (k == 0) run.v0 = v;
    if (k > 0) {
      run.dissipated += period * (last_rate + rate) / 2;
      run.growth += std::max(0.0, v - last);
    }
    last = v;
    last_rate = rate;
    if (t >= duration - 1.0) run.z1_max_last = std::max(run.z1_max_last, std::fabs(law.z[0]));
    const double u = bs2.Update(sensor, ref).u;
    EXPECT_LT(std::fabs(u), p.u_max) << "t = " << t;  // never saturated: the law is exact
    trajectory.Step(0.002 * std::sin(2 * kPi * 2.0 * t));
    const int n = 20;
    const double hs = period / n;
    for (int i = 0; i < n; ++i) {
      const auto add = [](const State& a, const State& b, double g) {
        State o;
        for (int j = 0; j < 5; ++j) o[j] = a[j] + g * b[j];
        return o;
      };
      const State k1 = DesignModelRate(p, theta_true, x, u);
      const State k2 = DesignModelRate(p, theta_true, add(x, k1, hs / 2), u);
      const State k3 = DesignModelRate(p, theta_true, add(x, k2, hs / 2), u);
      const State k4 = DesignModelRate(p, theta_true, add(x, k3, hs), u);
      for (int j = 0; j < 5; ++j) x[j] += hs / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
  }
  run.v_end = last;
  run.theta_end = bs2.theta_hat();
  return run;
}

TEST(FullBacksteppingController, LyapunovFunctionFallsOnTheDesignModel) {
  // theta = k/M of the nominal plant against the prior k*/M* = 0.8 k / 0.9 M; adaptation 100x
  // the shipped gain so that the tuning functions carry weight and theta_hat converges.
  const FullBacksteppingSettings s = Shipped(1e-3);
  const double theta_true = s.theta_prior * 0.9 / 0.8;
  const LyapunovRun run = Closed(2e-5, theta_true, 2.0, 100.0);
  // V' = -sum c_i L_i z_i^2 (docs/bs2.md): V(t) - V(0) = -dissipated, here to 0.2 %, the
  // sampled law's first-order error; V never grows by more than 1e-6 of V(0) in all.
  EXPECT_LT(run.growth, 1e-6 * run.v0);
  EXPECT_LT(std::fabs(run.v_end - run.v0 + run.dissipated), 0.01 * run.dissipated);
  EXPECT_LT(run.v_end, 0.2 * run.v0);
  // theta_hat moves from the prior (1409 1/s^2) most of the way to the truth (1585).
  EXPECT_GT(run.theta_end, s.theta_prior + 0.6 * (theta_true - s.theta_prior));
  EXPECT_LT(run.theta_end, theta_true + 0.05 * (theta_true - s.theta_prior));
  EXPECT_LT(run.z1_max_last, 0.02 * 0.002);
}

TEST(FullBacksteppingController, PredictedSpoolFollowsTheAppliedVoltage) {
  // The spool estimate is the exact ZOH step of the spool driven by the clamped voltage: with
  // u held at the limit it settles at x_v = 1 (u / u_max), never beyond.
  FullBacksteppingController bs2(Shipped(1e-3));
  SensorSample far;
  far.y = -0.02;  // 20 mm short: the law asks for far more than u_max
  for (int k = 0; k < 200; ++k) {
    const double u = bs2.Update(far, Reference{}).u;
    EXPECT_EQ(u, 10.0);
  }
  EXPECT_NEAR(bs2.spool_position(), 1.0, 1e-6);
  EXPECT_NEAR(bs2.spool_rate(), 0.0, 1e-3);
  EXPECT_EQ(bs2.theta_hat(), bs2.settings().theta_prior);  // saturated: no adaptation
}

TEST(FullBacksteppingController, CountedUpdateIsTheSameUpdate) {
  FullBacksteppingController a(Shipped(1e-3)), b(Shipped(1e-3));
  SensorSample s;
  s.y = 1e-3;
  s.v = 0.01;
  s.p_a = 6e6;
  s.p_b = 5e6;
  Reference r;
  r.y = 1.2e-3;
  r.dy = 0.02;
  r.higher = {10, -300, 4000};
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(a.Update(s, r).u, b.CountedUpdate(s, r).u);
    ASSERT_EQ(a.theta_hat(), b.theta_hat());
  }
  EXPECT_NE(a.theta_hat(), a.settings().theta_prior);
}

}  // namespace
}  // namespace nhms
