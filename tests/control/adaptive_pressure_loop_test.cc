// The cascades' inner loop (control/adaptive_pressure_loop.h) on the pressure loop's design model
// (control/pressure_design_model.h) at known gains: each command is the PID with K_P, K_D and K_I
// scaled by what the estimator has learnt, by docs/control.md "Inner loop: the gain it knows",
//     K_P, K_D / (g (1 + lag / 10 ms)),  K_I / (max(theta_q, 1) (1 + lag / 2.5 ms)),
//     g = theta_q for theta_q >= 1, theta_q^0.5 below,
// K_I also times the rest hold's share, plus the overlap's step near rest; the estimate holds when
// bypassed, beyond the stroke and while the command saturated.
#include "nhms/control/adaptive_pressure_loop.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "control/pressure_design_model.h"

namespace nhms {
namespace {

using test::NominalHydraulics;
using test::NominalSpool;
using test::PressureDesignModel;

constexpr double kPeriod = 0.005;  // s
constexpr double kStroke = 0.048;  // m, the adaptation's

PressurePidGains Gains() {
  PressurePidGains g;
  g.kp = 1e-6;
  g.ki = 2e-5;
  g.kd = 2e-9;
  g.derivative_filter = 0.002;
  g.velocity_feedforward = 11.88;  // A u_max / (K_v sqrt(p_S / 2))
  g.u_max = 10;
  return g;
}

PressureLoopGainEstimator Estimator() {
  PressureGainEstimatorSettings settings;
  settings.filter_rate = 50;
  settings.forgetting_time = 2;
  settings.initial_covariance = 1e4;
  settings.box = Interval{0.3, 3};
  settings.lag_box = Interval{-0.005, 0.02};
  settings.min_opening = 0.05;
  return PressureLoopGainEstimator(settings, NominalHydraulics(), NominalSpool(), kPeriod);
}

// config/controllers.yaml's casc.pressure_gain_estimator keys.
PidNormalisation Normalisation() { return {0.5, 100, 400}; }

// observer_rate 0: the PID always takes the sensor's p_L.
AdaptivePressureLoop Loop(double observer_rate = 0) {
  return AdaptivePressureLoop(PressurePid(Gains(), kPeriod), Estimator(),
                              LoadPressureObserver(observer_rate, kPeriod), Normalisation(),
                              kStroke);
}

// docs/control.md's scale, written out from its formula.
PidGainScale DocumentedScale(double theta_q, double lag_s, double integral_share) {
  const double lag = std::max(lag_s, 0.0);
  const double g = theta_q >= 1 ? theta_q : std::sqrt(theta_q);
  return {1 / (g * (1 + lag / 0.010)),
          integral_share / (std::max(theta_q, 1.0) * (1 + lag / 0.0025))};
}

struct TrackedRun {
  double gain_ratio;      // the estimate at the end
  double worst_mismatch;  // V: the loop's command against the PID at the documented scale
  int holding_steps;      // commands given while the rest hold held
};

// `seconds` of a pressure swing on the design model at theta_q (theta_b = 1), the load moving
// sinusoidally at y(t) + `offset`; the rest hold holds (K_I x 0.25) in the second half. Beside
// the loop, a PressurePid fed the same errors runs at DocumentedScale of the loop's estimates.
TrackedRun Track(double theta_q, double seconds, double offset = 0) {
  AdaptivePressureLoop loop = Loop();
  PressurePid reference(Gains(), kPeriod);
  PressureDesignModel plant(theta_q, 1.0);
  RestHoldSettings hold_settings;
  hold_settings.zone = 1e-3;
  hold_settings.release = 2e-3;
  hold_settings.reference_rate = 1;
  hold_settings.integral_share = 0.25;
  RestHold hold(hold_settings);
  const auto y_of = [&](double t) { return offset + 0.004 * (1 - std::cos(20 * t)); };
  const auto v_of = [](double t) { return 0.08 * std::sin(20 * t); };
  TrackedRun run{0, 0, 0};
  double t = 0;
  for (int k = 0; k * kPeriod < seconds; ++k) {
    const double p = plant.p_l();
    loop.Observe<double>(p, y_of(t), !loop.saturated());
    // In the second half the hold engages (z1 = 0, the reference "still"): K_I x its share.
    hold.Update(2 * k * kPeriod < seconds ? 1.0 : 0.0, 0.0);
    if (hold.holding()) ++run.holding_steps;
    const double p_ref = 20e5 * std::sin(7 * t) + 10e5 * std::sin(31 * t);
    const double u_ff = loop.velocity_feedforward() * v_of(t);
    const PidGainScale scale = DocumentedScale(loop.estimator().gain_ratio(),
                                               loop.estimator().lag(), hold.integral_share());
    const double expected = reference.UpdateScaled<double>(p_ref, p, u_ff, scale);
    const double u = loop.Command<double>(p_ref, p, u_ff, hold);
    run.worst_mismatch = std::max(run.worst_mismatch, std::fabs(u - expected));
    plant.Advance(u, t, kPeriod, v_of);
    t += kPeriod;
  }
  run.gain_ratio = loop.estimator().gain_ratio();
  return run;
}

// A loop gain twice the nominal: the estimate finds it and the PID runs at about half its
// gains; half the nominal: K_P, K_D raised by the square root only, K_I not at all.
TEST(AdaptivePressureLoop, ScalesThePidByTheDocumentedFormulaOfItsEstimates) {
  for (const double theta_q : {2.0, 0.5}) {
    const TrackedRun run = Track(theta_q, 8.0);
    // The estimate moved well away from 1, so a wrong scale would show in the commands.
    EXPECT_NEAR(run.gain_ratio, theta_q, 0.1 * theta_q) << "theta_q " << theta_q;
    EXPECT_LE(run.worst_mismatch, 1e-12) << "theta_q " << theta_q;
    EXPECT_GT(run.holding_steps, 700) << "the hold's share was exercised";
  }
}

// The same swing with the load beyond the adaptation stroke: the estimate holds at its prior and
// the PID runs at its own gains.
TEST(AdaptivePressureLoop, HoldsTheEstimateBeyondTheAdaptationStroke) {
  const TrackedRun run = Track(2.0, 4.0, kStroke + 1e-3);
  EXPECT_EQ(run.gain_ratio, 1.0);
  EXPECT_LE(run.worst_mismatch, 1e-12);
}

// With the valve bypassed (--ideal-inner-loop) the estimates hold for good, also after Reset;
// the commands are the PID's at the config's gains.
TEST(AdaptivePressureLoop, BypassedItNeverAdapts) {
  AdaptivePressureLoop loop = Loop();
  loop.Bypass();
  PressurePid reference(Gains(), kPeriod);
  PressureDesignModel plant(2.0, 1.0);
  const RestHold moving(RestHoldSettings{});
  const auto v_of = [](double t) { return 0.08 * std::sin(20 * t); };
  double worst = 0;
  for (int k = 0; k < 800; ++k) {
    const double t = k * kPeriod;
    if (k == 400) {
      loop.Reset();
      reference.Reset();
    }
    const double p = plant.p_l();
    loop.Observe<double>(p, 0.004 * (1 - std::cos(20 * t)), true);
    const double p_ref = 20e5 * std::sin(7 * t);
    const double u_ff = loop.velocity_feedforward() * v_of(t);
    const double expected = reference.UpdateScaled<double>(p_ref, p, u_ff, {});
    const double u = loop.Command<double>(p_ref, p, u_ff, moving);
    worst = std::max(worst, std::fabs(u - expected));
    plant.Advance(u, t, kPeriod, v_of);
  }
  EXPECT_EQ(loop.estimator().gain_ratio(), 1.0);
  EXPECT_EQ(loop.estimator().bulk_ratio(), 1.0);
  EXPECT_EQ(worst, 0.0);
}

// Reset forgets the estimate and the PID's state: the next command is a fresh loop's.
TEST(AdaptivePressureLoop, ResetGivesAFreshLoop) {
  AdaptivePressureLoop loop = Loop();
  PressureDesignModel plant(2.0, 1.0);
  const RestHold moving(RestHoldSettings{});
  const auto v_of = [](double t) { return 0.08 * std::sin(20 * t); };
  for (int k = 0; k < 1200; ++k) {
    const double t = k * kPeriod;
    loop.Observe<double>(plant.p_l(), 0.004 * (1 - std::cos(20 * t)), true);
    const double u = loop.Command<double>(20e5 * std::sin(7 * t), plant.p_l(),
                                          loop.velocity_feedforward() * v_of(t), moving);
    plant.Advance(u, t, kPeriod, v_of);
  }
  ASSERT_GT(std::fabs(loop.estimator().gain_ratio() - 1.0), 0.3) << "it had learnt something";
  loop.Reset();
  EXPECT_EQ(loop.estimator().gain_ratio(), 1.0);
  AdaptivePressureLoop fresh = Loop();
  loop.Observe<double>(5e5, 0.0, true);
  fresh.Observe<double>(5e5, 0.0, true);
  EXPECT_EQ(loop.Command<double>(20e5, 5e5, 0.3, moving),
            fresh.Command<double>(20e5, 5e5, 0.3, moving));
}

// The clamp at +-u_max is reported, and a saturated command holds the estimate (the caller passes
// !saturated() as `adapt`, as the cascades do).
TEST(AdaptivePressureLoop, ReportsSaturation) {
  AdaptivePressureLoop loop = Loop();
  const RestHold moving(RestHoldSettings{});
  loop.Observe<double>(0.0, 0.0, true);
  EXPECT_EQ(loop.Command<double>(1e9, 0.0, 0.0, moving), 10.0);
  EXPECT_TRUE(loop.saturated());
  loop.Observe<double>(0.0, 0.0, true);
  EXPECT_EQ(loop.Command<double>(-1e9, 0.0, 0.0, moving), -10.0);
  EXPECT_TRUE(loop.saturated());
  AdaptivePressureLoop inside = Loop();
  inside.Observe<double>(0.0, 0.0, true);
  EXPECT_NEAR(inside.Command<double>(1e5, 0.0, 0.0, moving), 1e5 * (1e-6 + 2e-5 * kPeriod), 1e-12);
  EXPECT_FALSE(inside.saturated());
  EXPECT_EQ(inside.velocity_feedforward(), 11.88);
}

// Near its target (within approach, not holding) the command steps what is left of the overlap
// to the last command, x_ov u_max - |u|, in the direction of p_Ld - p_L, blended by tanh over
// overlap_blend: the same loop without the step gives the command less exactly that.
TEST(AdaptivePressureLoop, NearRestItStepsWhatIsLeftOfTheOverlap) {
  RestHoldSettings settings;
  settings.zone = 5e-6;
  settings.release = 1e-5;
  settings.reference_rate = 1e-5;
  settings.approach = 1e-4;
  settings.integral_share = 0;
  settings.overlap_step = 0.2;    // V
  settings.overlap_blend = 2000;  // Pa
  RestHoldSettings no_step = settings;
  no_step.overlap_blend = 0;
  const double p_ld = 1000, p = 0;  // Pa
  // z1: far (beyond approach), near (within approach, not holding), holding (within zone).
  constexpr double kFar = 1e-3, kNear = 5e-5, kHolding = 0;
  // Two commands: the first far from the target with u_ff (V), the second at z1.
  const auto difference = [&](double u_ff, double z1, double* first_u) {
    AdaptivePressureLoop with = Loop(), without = Loop();
    RestHold hold_with(settings), hold_without(no_step);
    hold_with.Update(kFar, 0);
    hold_without.Update(kFar, 0);
    *first_u = with.Command<double>(p_ld, p, u_ff, hold_with);
    EXPECT_EQ(*first_u, without.Command<double>(p_ld, p, u_ff, hold_without));
    hold_with.Update(z1, 0);
    hold_without.Update(z1, 0);
    return with.Command<double>(p_ld, p, 0.0, hold_with) -
           without.Command<double>(p_ld, p, 0.0, hold_without);
  };
  double u1 = 0;
  // Inside the overlap (|u1| < 0.2 V): the rest of it, towards p_Ld.
  const double stepped = difference(0.05, kNear, &u1);
  ASSERT_LT(std::fabs(u1), 0.2);
  EXPECT_NEAR(stepped, (0.2 - std::fabs(u1)) * std::tanh(p_ld / 2000), 1e-12);
  EXPECT_GT(stepped, 0.05);
  // A last command past the overlap's edge, as a held load's: nothing left to step.
  EXPECT_EQ(difference(0.3, kNear, &u1), 0.0);
  ASSERT_GE(std::fabs(u1), 0.2);
  // Holding, or away from the target: no step.
  EXPECT_EQ(difference(0.05, kHolding, &u1), 0.0);
  EXPECT_EQ(difference(0.05, kFar, &u1), 0.0);
}

// Settled at a still target (rest_hold.h) the PID takes p_L from the observer, so the sensor's
// noise moves the command less: on the design model holding 10 bar against 7 kPa of noise, the
// command's swing with the observer at 10/s is a tenth of the sensor-fed one's (bound: a fifth);
// until settled (the first settle_periods updates near) both loops command alike.
TEST(AdaptivePressureLoop, SettledItTakesTheObserversPressure) {
  RestHoldSettings settings;
  settings.zone = 0;  // never holds: K_I runs on
  settings.reference_rate = 1;
  settings.approach = 1;
  settings.settle_periods = 40;
  const auto still = [](double) { return 0.0; };
  const auto run = [&](double observer_rate, double* first_difference) {
    AdaptivePressureLoop loop = Loop(observer_rate), sensor_fed = Loop(0);
    PressureDesignModel plant(1.0, 1.0);
    RestHold hold(settings);
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0, 7e3);
    double sum = 0, sum_sq = 0, worst_before = 0;
    const int n = 2000;
    for (int k = 0; k < n; ++k) {
      const double p = plant.p_l() + noise(rng);
      loop.Observe<double>(p, 0.0, true);
      sensor_fed.Observe<double>(p, 0.0, true);
      hold.Update(0.0, 0.0);
      const double u = loop.Command<double>(10e5, p, 0.0, hold);
      const double u_sensor = sensor_fed.Command<double>(10e5, p, 0.0, hold);
      if (!hold.settled()) worst_before = std::max(worst_before, std::fabs(u - u_sensor));
      plant.Advance(u, k * kPeriod, kPeriod, still);
      if (k >= n / 2) {
        sum += u;
        sum_sq += u * u;
      }
    }
    *first_difference = worst_before;
    const int kept = n - n / 2;  // the second half
    const double samples = kept;
    const double m = sum / samples;
    return std::sqrt(sum_sq / samples - m * m);
  };
  double before_observed = 0, before_sensor = 0;
  const double observed = run(10, &before_observed), sensor = run(0, &before_sensor);
  EXPECT_LT(observed, 0.2 * sensor);
  EXPECT_EQ(before_observed, 0.0);
}

}  // namespace
}  // namespace nhms
