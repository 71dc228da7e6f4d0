#include "nhms/control/pi_position_controller.h"

#include <gtest/gtest.h>

namespace nhms {
namespace {

constexpr double kT = 0.005;

TEST(PiPositionController, ProportionalPlusIntegralOfTheFilteredReferenceError) {
  PiPositionController pi({400.0, 3000.0, 10.0}, kT);
  EXPECT_EQ(pi.name(), "pi");
  SensorSample s;
  s.t = 1.0;
  s.y = 0.001;
  Reference r;
  r.y = 0.002;  // e = y_r - y = 1 mm
  ControlOutput out = pi.Update(s, r);
  EXPECT_NEAR(out.u, 400 * 1e-3 + 3000 * kT * 1e-3, 1e-12);
  EXPECT_EQ(out.p_l_desired, 0.0);
  out = pi.Update(s, r);
  EXPECT_NEAR(out.u, 400 * 1e-3 + 2 * 3000 * kT * 1e-3, 1e-12);
  EXPECT_NEAR(pi.state().z1, -1e-3, 1e-15);  // z1 = y - y_r
  EXPECT_EQ(pi.state().t, 1.0);
  EXPECT_EQ(pi.state().u, out.u);
  EXPECT_EQ(pi.state().reference.y, 0.002);
  pi.Reset();
  EXPECT_EQ(pi.integral(), 0.0);
  EXPECT_EQ(pi.state().u, 0.0);
}

TEST(PiPositionController, ClampsAndDoesNotWindUp) {
  PiPositionController pi({400.0, 3000.0, 10.0}, kT);
  SensorSample s;
  Reference far;
  far.y = 0.02;  // 20 mm for 5 s: P gives 8 V, the integral 0.3 V per sample until the limit
  double u = 0;
  for (int k = 0; k < 1000; ++k) u = pi.Update(s, far).u;
  EXPECT_NEAR(u, 10.0, 1e-12);
  EXPECT_NEAR(pi.integral(), 2.0, 1e-12);  // stopped where P + I reached u_max
  // The error reverses: u leaves the limit on the first sample (a wound-up 300 V would not).
  Reference back;
  back.y = -0.001;
  const double frozen = pi.integral();
  u = pi.Update(s, back).u;
  EXPECT_NEAR(u, -0.4 + frozen - 3000 * kT * 1e-3, 1e-9);
  Reference low;
  low.y = -0.05;
  for (int k = 0; k < 1000; ++k) pi.Update(s, low);
  EXPECT_EQ(pi.Update(s, low).u, -10.0);
  EXPECT_GE(pi.integral(), -10.0);
}

}  // namespace
}  // namespace nhms
