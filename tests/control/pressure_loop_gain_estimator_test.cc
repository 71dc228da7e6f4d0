// The pressure loop's gain estimator (control/pressure_loop_gain_estimator.h) on its design
// model: a plant that is the chamber equation with beta K_v and beta scaled by known factors,
// its valve flow through the nominal spool and overlap. The estimate must converge to them
// (within 2 %: within a period p_L moves under the root of the drop, which the regressor holds).

#include "nhms/control/pressure_loop_gain_estimator.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "control/pressure_design_model.h"

namespace nhms {
namespace {

using test::NominalHydraulics;
using test::NominalSpool;
using test::PressureDesignModel;

// The design model (control/pressure_design_model.h), its load moving as v(t) = v0 sin(w t).
// Returns the estimator's theta after `seconds`. `spool_slowdown` divides the plant's spool
// bandwidth (the estimator keeps the nominal one).
std::array<double, 3> Identify(double theta_q, double theta_b, double seconds, double p0,
                               double spool_slowdown = 1) {
  const HydraulicDesign h = NominalHydraulics();
  const double T = 0.005;
  PressureGainEstimatorSettings settings;
  settings.filter_rate = 50;
  settings.forgetting_time = 2;
  settings.initial_covariance = p0;
  settings.box = Interval{0.3, 3};
  settings.lag_box = Interval{-0.005, 0.02};
  settings.min_opening = 0.05;
  PressureLoopGainEstimator estimator(settings, h, NominalSpool(), T);

  PressureDesignModel plant(theta_q, theta_b, spool_slowdown);
  double t = 0;
  const auto y_of = [](double time) { return 0.004 * (1 - std::cos(20 * time)); };
  const auto v_of = [](double time) { return 0.08 * std::sin(20 * time); };
  for (int k = 0; k * T < seconds; ++k) {
    const double p = plant.p_l();
    estimator.Observe<double>(p, y_of(t), true);
    // The load flow's voltage and a P loop on a pressure swing: both parameters excited, p_L
    // bounded.
    const double p_ref = 20e5 * std::sin(7 * t) + 10e5 * std::sin(31 * t);
    const double u =
        std::clamp(h.area * v_of(t) * h.u_max / (h.flow_gain * std::sqrt(h.supply_pressure / 2)) +
                       1e-6 / theta_q * (p_ref - p),
                   -h.u_max, h.u_max);
    estimator.Command<double>(u, p);
    plant.Advance(u, t, T, v_of);
    t += T;
  }
  return {estimator.gain_ratio(), estimator.bulk_ratio(), estimator.lag()};
}

TEST(PressureLoopGainEstimator, ConvergesToTheGainsOfItsDesignModel) {
  for (const auto& [q, b] : {std::pair{1.0, 1.0}, {2.1, 1.5}, {0.5, 0.5}, {1.4, 1.0}}) {
    const std::array<double, 3> theta = Identify(q, b, 20.0, 1e4);
    EXPECT_NEAR(theta[0], q, 0.02 * q) << "theta_q for " << q << ", " << b;
    EXPECT_NEAR(theta[1], b, 0.02 * b) << "theta_b for " << q << ", " << b;
    EXPECT_NEAR(theta[2], 0, 2.5e-4) << "lag for " << q << ", " << b;
  }
}

// A spool at half the model's bandwidth lags it by about 2 zeta (1/w - 1/w*) = 2.8 ms: the lag
// term takes it, and the gain stays unbiased.
TEST(PressureLoopGainEstimator, TakesASlowerSpoolAsALagNotAsALowerGain) {
  const std::array<double, 3> theta = Identify(1.0, 1.0, 20.0, 1e4, 2.0);
  EXPECT_NEAR(theta[0], 1.0, 0.05);
  EXPECT_NEAR(theta[2], 2.8e-3, 0.75e-3);
}

TEST(PressureLoopGainEstimator, StaysInItsBox) {
  const std::array<double, 3> theta = Identify(5.0, 4.0, 4.0, 1e4);
  EXPECT_LE(theta[0], 3.0);
  EXPECT_LE(theta[1], 3.0);
  EXPECT_GE(theta[0], 0.3);
  EXPECT_GE(theta[1], 0.3);
}

TEST(PressureLoopGainEstimator, WithoutCovarianceItNeverMoves) {
  PressureGainEstimatorSettings settings;
  settings.filter_rate = 50;
  settings.forgetting_time = 2;
  settings.box = Interval{0.3, 3};
  PressureLoopGainEstimator estimator(settings, NominalHydraulics(), NominalSpool(), 0.005);
  for (int k = 0; k < 400; ++k) {
    estimator.Observe<double>(1e5 * k, 1e-4 * k, true);
    estimator.Command<double>(5.0, 1e5 * k);
  }
  EXPECT_EQ(estimator.gain_ratio(), 1.0);
  EXPECT_EQ(estimator.bulk_ratio(), 1.0);
}

}  // namespace
}  // namespace nhms
