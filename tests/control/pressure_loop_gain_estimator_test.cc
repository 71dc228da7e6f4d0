// The pressure loop's gain estimator (control/pressure_loop_gain_estimator.h) on its design
// model: a plant that is the chamber equation with beta K_v and beta scaled by known factors,
// its valve flow through the nominal spool and overlap. The estimate must converge to them
// (within 2 %: within a period p_L moves under the root of the drop, which the regressor holds).

#include "nhms/control/pressure_loop_gain_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace nhms {
namespace {

HydraulicDesign Nominal() {
  HydraulicDesign h;
  h.area = 946e-6;
  h.volume = 1.2e-3;
  h.bulk_modulus = 7e8;
  h.leakage = 2e-12;
  h.flow_gain = 3.56e-7;
  h.supply_pressure = 100e5;
  h.u_max = 10;
  h.overlap = 0.02;
  return h;
}

// The design model, integrated finely over each period with the voltage held: spool (nominal),
// dp_L/dt = (2 beta* / V0) (theta_q K_v* x_e sqrt((p_S - s p_L) / 2) - theta_b (A v + C_l p_L)),
// v(t) = v0 sin(w t). Returns the estimator's theta after `seconds`.
// `spool_slowdown` divides the plant's spool bandwidth (the estimator keeps the nominal one).
std::array<double, 3> Identify(double theta_q, double theta_b, double seconds, double p0,
                              double spool_slowdown = 1) {
  const HydraulicDesign h = Nominal();
  const SpoolDesign spool{502.655, 0.7};
  const SpoolDesign plant_spool{spool.omega / spool_slowdown, spool.zeta};
  const double T = 0.005;
  PressureGainEstimatorSettings settings;
  settings.filter_rate = 50;
  settings.forgetting_time = 2;
  settings.initial_covariance = p0;
  settings.box = Interval{0.3, 3};
  settings.lag_box = Interval{-0.005, 0.02};
  settings.min_opening = 0.05;
  PressureLoopGainEstimator estimator(settings, h, spool, T);

  const double stiffness = 2 * h.bulk_modulus / h.volume;
  const int substeps = 200;
  const double dt = T / substeps;
  double x = 0, w = 0, p = 0, t = 0;
  const auto y_of = [](double time) { return 0.004 * (1 - std::cos(20 * time)); };
  const auto v_of = [](double time) { return 0.08 * std::sin(20 * time); };
  for (int k = 0; k * T < seconds; ++k) {
    estimator.Observe<double>(p, y_of(t), true);
    // The load flow's voltage and a P loop on a pressure swing: both parameters excited, p_L
    // bounded.
    const double p_ref = 20e5 * std::sin(7 * t) + 10e5 * std::sin(31 * t);
    const double u = std::clamp(
        h.area * v_of(t) * h.u_max / (h.flow_gain * std::sqrt(h.supply_pressure / 2)) +
            1e-6 / theta_q * (p_ref - p),
        -h.u_max, h.u_max);
    estimator.Command<double>(u, p);
    for (int i = 0; i < substeps; ++i) {
      const double s = t + i * dt;
      // Explicit midpoint.
      const auto rates = [&](double xv, double wv, double pl, double time, double out[3]) {
        out[0] = wv;
        out[1] = plant_spool.omega * plant_spool.omega * (u / h.u_max - xv) -
                 2 * plant_spool.zeta * plant_spool.omega * wv;
        const double xe = xv > h.overlap ? xv - h.overlap : (xv < -h.overlap ? xv + h.overlap : 0);
        const double drop = xe >= 0 ? h.supply_pressure - pl : h.supply_pressure + pl;
        out[2] = stiffness * (theta_q * h.flow_gain * xe * std::sqrt(std::max(drop, 0.0) / 2) -
                              theta_b * (h.area * v_of(time) + h.leakage * pl));
      };
      double k1[3], k2[3];
      rates(x, w, p, s, k1);
      rates(x + 0.5 * dt * k1[0], w + 0.5 * dt * k1[1], p + 0.5 * dt * k1[2], s + 0.5 * dt, k2);
      x += dt * k2[0];
      w += dt * k2[1];
      p += dt * k2[2];
    }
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
  PressureLoopGainEstimator estimator(settings, Nominal(), SpoolDesign{502.655, 0.7}, 0.005);
  for (int k = 0; k < 400; ++k) {
    estimator.Observe<double>(1e5 * k, 1e-4 * k, true);
    estimator.Command<double>(5.0, 1e5 * k);
  }
  EXPECT_EQ(estimator.gain_ratio(), 1.0);
  EXPECT_EQ(estimator.bulk_ratio(), 1.0);
}

}  // namespace
}  // namespace nhms
