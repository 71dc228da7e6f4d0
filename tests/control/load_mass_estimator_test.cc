// The load-mass estimator (load_mass_estimator.h) on a load whose equation is its own model's,
// A p_L = M a + k y + d v + F_c tanh(v / v_s), driven by a pressure of two sines: it finds M at
// the model's mass and at four times it, holds while told the valve saturates, and the schedule
// it feeds (heavy_load_schedule.h) raises L2 between its mass ratios, gated.

#include "nhms/control/load_mass_estimator.h"

#include <cmath>

#include <gtest/gtest.h>

#include "nhms/control/heavy_load_schedule.h"

namespace nhms {
namespace {

constexpr double kPeriod = 0.005;  // s

LoadModel Design() {
  LoadModel m;
  m.mass = 36.9;  // kg, 0.9 x 41
  m.area = 1.04e-3;
  m.stiffness = 52000;
  m.damping = 400;
  m.sigma1 = 130;
  m.sigma2 = 450;
  m.f_coulomb = 100;
  m.v_stribeck = 1e-3;
  return m;
}

LoadMassEstimatorSettings Settings() { return {30, 5}; }

// `seconds` of the load at `mass` (the design's other parameters), integrated at 1 kHz and
// sampled every period; `adapt_from` s: the estimator is told to hold before it.
double EstimatedRatio(double mass, double seconds, double adapt_from = 0) {
  const LoadModel d = Design();
  LoadMassEstimator estimator(Settings(), d, kPeriod);
  double y = 0, v = 0, t = 0;
  const int substeps = 5;
  for (int k = 0; k * kPeriod < seconds; ++k) {
    const double p_l = 8e5 * std::sin(2 * M_PI * 5 * t) + 3e5 * std::sin(2 * M_PI * 1.3 * t);
    estimator.Update(y, v, p_l, t >= adapt_from);
    for (int i = 0; i < substeps; ++i) {
      const double h = kPeriod / substeps;
      const double force = d.area * p_l - d.stiffness * y - (d.damping + d.sigma1 + d.sigma2) * v -
                           d.f_coulomb * std::tanh(v / d.v_stribeck);
      v += h * force / mass;
      y += h * v;
    }
    t += kPeriod;
  }
  return estimator.mass_ratio();
}

TEST(LoadMassEstimator, FindsTheModelsMassAndFourTimesIt) {
  EXPECT_NEAR(EstimatedRatio(Design().mass, 6), 1.0, 0.05);
  EXPECT_NEAR(EstimatedRatio(4 * Design().mass, 6), 4.0, 0.2);
  // Within one second of the sines it is past the schedule's upper end.
  EXPECT_GT(EstimatedRatio(4 * Design().mass, 1), 3.5);
}

TEST(LoadMassEstimator, HoldsWhileTheValveSaturates) {
  EXPECT_EQ(EstimatedRatio(4 * Design().mass, 3, 10), 1.0);  // never told it may adapt
}

TEST(HeavyLoadSchedule, RaisesL2BetweenItsMassRatiosAsTheGateAllows) {
  const HeavyLoadSchedule s{110, 1.5, 3.5};
  EXPECT_EQ(s.L2(70, 1.0, 1.0), 70.0);
  EXPECT_EQ(s.L2(70, 1.5, 1.0), 70.0);
  EXPECT_DOUBLE_EQ(s.L2(70, 2.5, 1.0), 90.0);
  EXPECT_EQ(s.L2(70, 9.0, 1.0), 110.0);
  EXPECT_DOUBLE_EQ(s.L2(70, 9.0, 0.5), 90.0);  // half-way soft oil
  EXPECT_EQ(s.L2(70, 9.0, 0.0), 70.0);         // soft oil: the design's
}

}  // namespace
}  // namespace nhms
