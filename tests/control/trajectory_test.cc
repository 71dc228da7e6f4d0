#include "nhms/control/trajectory.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace nhms {
namespace {

TEST(BesselTrajectory, AnalogMagnitudeMatchesPhaseNormalisedBessel) {
  // |H(j w)| of scipy bessel(12, 150, analog=True, norm='phase') (issue 3).
  const BesselTrajectory filter(150.0, 0.005);
  const std::vector<std::pair<double, double>> expected = {{1, 0.999920},   {10, 0.992054},
                                                           {50, 0.817649},  {100, 0.435201},
                                                           {150, 0.132693}, {300, 2.08677e-4}};
  for (const auto& [omega, magnitude] : expected) {
    EXPECT_NEAR(filter.AnalogMagnitude(omega), magnitude, 1e-5 * magnitude) << "w = " << omega;
  }
  EXPECT_NEAR(filter.AnalogMagnitude(0.0), 1.0, 1e-12);  // DC gain
}

TEST(BesselTrajectory, StartsAtRestWithZeroOutputAndDerivatives) {
  BesselTrajectory filter(150.0, 0.005);
  Reference r = filter.output();
  EXPECT_EQ(r.y, 0.0);
  EXPECT_EQ(r.dy, 0.0);
  EXPECT_EQ(r.ddy, 0.0);
  filter.Step(0.01);
  filter.Reset();
  r = filter.output();
  EXPECT_EQ(r.y, 0.0);
  EXPECT_EQ(r.dy, 0.0);
  EXPECT_EQ(r.ddy, 0.0);
}

TEST(BesselTrajectory, StepResponseSettlesToTheStepWithDerivativesToZero) {
  BesselTrajectory filter(150.0, 0.005);
  for (int k = 0; k < 200; ++k) filter.Step(1.0);  // 1 s, ~50 time constants of the filter
  const Reference r = filter.output();
  EXPECT_NEAR(r.y, 1.0, 1e-12);
  EXPECT_NEAR(r.dy, 0.0, 1e-9);
  EXPECT_NEAR(r.ddy, 0.0, 1e-6);
}

TEST(BesselTrajectory, RelativeDegreeTwelveMeansASmoothStart) {
  // After one held step the output is O(T^12): still zero to double precision in y_r.
  BesselTrajectory filter(150.0, 0.005);
  filter.Step(1.0);
  const Reference r = filter.output();
  EXPECT_GT(r.y, 0.0);
  EXPECT_LT(r.y, 1e-6);
  EXPECT_LT(r.dy, 1e-3);
}

TEST(BesselTrajectory, DiscretisationIsExactForAHeldInput) {
  // One 5 ms step and 500 steps of 10 us with the same held input reach the same state.
  BesselTrajectory coarse(150.0, 0.005), fine(150.0, 1e-5);
  for (int k = 0; k < 40; ++k) {
    const double r = (k < 20) ? 0.01 : -0.002;
    coarse.Step(r);
    for (int i = 0; i < 500; ++i) fine.Step(r);
    const Reference a = coarse.output(), b = fine.output();
    ASSERT_NEAR(a.y, b.y, 1e-12) << "k = " << k;
    ASSERT_NEAR(a.dy, b.dy, 1e-9) << "k = " << k;
    ASSERT_NEAR(a.ddy, b.ddy, 1e-6) << "k = " << k;
  }
}

TEST(BesselTrajectory, DerivativesAgreeWithFiniteDifferencesOfTheOutput) {
  // Central differences at h = 10 us have error h^2/6 max|y'''| ~ 1e-8 relative here;
  // 1e-6 of the peak leaves room for rounding and still catches a wrong C A or C A^2.
  const double h = 1e-5;
  BesselTrajectory filter(150.0, h);
  std::vector<Reference> out;
  for (int k = 0; k < 10000; ++k) {  // 0.1 s of a 10 mm step, the steepest part
    out.push_back(filter.output());
    filter.Step(0.01);
  }
  double dy_peak = 0, ddy_peak = 0, dy_err = 0, ddy_err = 0;
  for (std::size_t k = 1; k + 1 < out.size(); ++k) {
    const double dy_fd = (out[k + 1].y - out[k - 1].y) / (2 * h);
    const double ddy_fd = (out[k + 1].dy - out[k - 1].dy) / (2 * h);
    dy_peak = std::max(dy_peak, std::fabs(out[k].dy));
    ddy_peak = std::max(ddy_peak, std::fabs(out[k].ddy));
    dy_err = std::max(dy_err, std::fabs(dy_fd - out[k].dy));
    ddy_err = std::max(ddy_err, std::fabs(ddy_fd - out[k].ddy));
  }
  EXPECT_GT(dy_peak, 0.25);  // m/s: the filter is fast, 10 mm in ~40 ms
  EXPECT_LT(dy_err, 1e-6 * dy_peak);
  EXPECT_LT(ddy_err, 1e-6 * ddy_peak);
}

TEST(BesselTrajectory, SinusoidIsPassedWithTheAnalogMagnitude) {
  // The state-space realisation has the transfer function of AnalogMagnitude: a 100 rad/s sine
  // sampled at 10 us comes out with |H(j 100)| = 0.435 (hold error ~ w h / 2 = 5e-4).
  const double h = 1e-5, omega = 100.0;
  BesselTrajectory filter(150.0, h);
  double peak = 0;
  for (int k = 0; k < 300000; ++k) {  // 3 s; the last 1 s (16 periods) is measured
    const double t = k * h;
    if (t > 2.0) peak = std::max(peak, std::fabs(filter.output().y));
    filter.Step(std::sin(omega * (t + h / 2)));  // held value at mid-interval: no hold delay
  }
  EXPECT_NEAR(peak, filter.AnalogMagnitude(omega), 1e-4);
}

}  // namespace
}  // namespace nhms
