#include "nhms/control/pressure_pid.h"

#include <gtest/gtest.h>

namespace nhms {
namespace {

constexpr double kT = 0.005;

PressurePidGains Gains(double kp, double ki, double kd, double tau, double kv) {
  PressurePidGains g;
  g.kp = kp;
  g.ki = ki;
  g.kd = kd;
  g.derivative_filter = tau;
  g.velocity_feedforward = kv;
  g.u_max = 10.0;
  return g;
}

TEST(PressurePid, ProportionalIntegralAndFeedforward) {
  PressurePid pid(Gains(1e-6, 1e-4, 0, 0, 12.0), kT);
  // e = 1 bar, v = 0.1 m/s: u = 12 * 0.1 + 1e-6 * 1e5 + 1e-4 * T * 1e5 per sample.
  EXPECT_NEAR(pid.Update(2e5, 1e5, 0.1), 1.2 + 0.1 + 0.05, 1e-12);
  EXPECT_NEAR(pid.Update(2e5, 1e5, 0.1), 1.2 + 0.1 + 0.10, 1e-12);
  EXPECT_NEAR(pid.integral(), 0.10, 1e-12);
  // No error, no velocity: only the integral remains.
  EXPECT_NEAR(pid.Update(1e5, 1e5, 0.0), 0.10, 1e-12);
  pid.Reset();
  EXPECT_EQ(pid.integral(), 0.0);
  EXPECT_NEAR(pid.Update(0.0, 0.0, -0.1), -1.2, 1e-12);
}

TEST(PressurePid, FilteredDerivativeHasNoFirstSampleKickAndDecaysWithItsTimeConstant) {
  const double kd = 1e-8, tau = 0.01;
  PressurePid pid(Gains(0, 0, kd, tau, 0), kT);
  EXPECT_EQ(pid.Update(1e5, 0, 0), 0.0);  // first sample: no history, no kick
  // A 1 bar jump in e: kd / (tau + T) * de, then geometric decay by tau / (tau + T).
  const double first = pid.Update(2e5, 0, 0);
  EXPECT_NEAR(first, kd * 1e5 / (tau + kT), 1e-12);
  const double second = pid.Update(2e5, 0, 0);
  EXPECT_NEAR(second, first * tau / (tau + kT), 1e-12);
  // A ramp of slope s settles at kd * s.
  PressurePid ramp(Gains(0, 0, kd, tau, 0), kT);
  double u = 0;
  for (int k = 0; k < 400; ++k) u = ramp.Update(1e7 * k * kT, 0, 0);  // 100 bar/s
  EXPECT_NEAR(u, kd * 1e7, 1e-9);
}

TEST(PressurePid, OutputIsClampedToUMax) {
  PressurePid pid(Gains(1e-5, 0, 0, 0, 0), kT);
  EXPECT_EQ(pid.Update(1e7, 0, 0), 10.0);  // 100 V asked
  EXPECT_TRUE(pid.saturated());
  EXPECT_EQ(pid.Update(-1e7, 0, 0), -10.0);
  EXPECT_NEAR(pid.Update(1e5, 0, 0), 1.0, 1e-12);
  EXPECT_FALSE(pid.saturated());
}

TEST(PressurePid, ConditionalIntegrationStopsWindupAndRecoversAtOnce) {
  // 2 s of a 50 bar error: P gives 5 V, the integral 0.25 V per sample until the limit.
  PressurePid pid(Gains(1e-6, 1e-5, 0, 0, 0), kT);
  double u = 0;
  for (int k = 0; k < 400; ++k) u = pid.Update(5e6, 0, 0);
  EXPECT_NEAR(u, 10.0, 1e-12);
  const double frozen = pid.integral();
  EXPECT_NEAR(frozen, 5.0, 1e-12);  // stopped where P + I reached u_max
  // A reversed error of -1 bar: a wound-up integral (400 * 0.25 = 100 V) would hold u at
  // +10 V for seconds; here u leaves the limit on the first sample.
  u = pid.Update(-1e5, 0, 0);
  EXPECT_NEAR(u, frozen - 0.1 - 1e-5 * kT * 1e5, 1e-9);
  // Saturated low, the same.
  PressurePid low(Gains(1e-6, 1e-5, 0, 0, 0), kT);
  for (int k = 0; k < 400; ++k) EXPECT_GE(low.Update(-5e6, 0, 0), -10.0);
  EXPECT_NEAR(low.integral(), -5.0, 1e-12);
  EXPECT_GT(low.Update(1e5, 0, 0), -10.0);
}

}  // namespace
}  // namespace nhms
