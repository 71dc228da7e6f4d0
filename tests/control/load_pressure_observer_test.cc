// The load-pressure observer (load_pressure_observer.h): it follows the chamber model's rise,
// averages the sensor's noise down, carries no offset when the model misses a constant rise, and
// its error decays at the rate it is given; rate 0 is the sensor.

#include "nhms/control/load_pressure_observer.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace nhms {
namespace {

constexpr double kPeriod = 0.005;  // s

// A true p_L that ramps and swings, its rise per period, and a noisy sensor of it.
struct Truth {
  double p(int k) const { return 2e5 + 50 * k + 3e4 * std::sin(0.02 * k); }
  double rise(int k) const { return p(k) - p(k - 1); }
};

TEST(LoadPressureObserver, AveragesTheSensorsNoiseDownWhereTheModelKnowsTheRise) {
  const Truth truth;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 7e3);  // Pa, the realistic sensors' p_L
  LoadPressureObserver observer(10, kPeriod);
  double sensor_sq = 0, estimate_sq = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double measured = truth.p(k) + noise(rng);
    const double estimate = observer.Update(measured, k == 0 ? 0.0 : truth.rise(k));
    if (k < 400) continue;  // the start's transient
    sensor_sq += std::pow(measured - truth.p(k), 2);
    estimate_sq += std::pow(estimate - truth.p(k), 2);
  }
  // Both poles at exp(-10 T): about a fifth of the sensor's RMS.
  EXPECT_LT(std::sqrt(estimate_sq / sensor_sq), 0.3);
}

TEST(LoadPressureObserver, CarriesNoOffsetWhenTheModelMissesAConstantRise) {
  const Truth truth;
  LoadPressureObserver observer(10, kPeriod);
  const double missed = 3e4;  // Pa per period: a leakage ten times the model's at 30 bar
  double estimate = 0;
  for (int k = 0; k < 2000; ++k) {
    estimate = observer.Update(truth.p(k), k == 0 ? 0.0 : truth.rise(k) - missed);
  }
  EXPECT_NEAR(estimate, truth.p(1999), 1.0);
}

TEST(LoadPressureObserver, ItsErrorDecaysAtItsRate) {
  // From a 1e5 Pa error, with both poles at z = exp(-rate T) the error goes as (1 - c n) z^n:
  // at 10/s after 0.5 s still more than 1 % of it (-2.6e3 Pa), after 1 s less than 0.1 %; at
  // 20/s it would be below 1 % by 0.5 s.
  LoadPressureObserver observer(10, kPeriod);
  observer.Update(1e5, 0.0);
  double after_half = 0, after_one = 0;
  for (int k = 1; k <= 200; ++k) {
    const double e = std::fabs(observer.Update(0.0, 0.0));
    if (k == 100) after_half = e;
    if (k == 200) after_one = e;
  }
  EXPECT_GT(after_half, 1e3);
  EXPECT_LT(after_one, 1e2);
}

TEST(LoadPressureObserver, AtRateZeroItIsTheSensor) {
  LoadPressureObserver observer(0, kPeriod);
  observer.Update(1e5, 0.0);
  EXPECT_EQ(observer.Update(2.5e5, 7e4), 2.5e5);
  EXPECT_EQ(observer.Update(-3e5, -1e3), -3e5);
}

TEST(LoadPressureObserver, RestartTakesTheSensorAndKeepsTheMissedRise) {
  LoadPressureObserver observer(10, kPeriod);
  for (int k = 0; k < 2000; ++k) observer.Update(1e5 + 100.0 * k, 0.0);  // rises 100 Pa a period
  observer.Restart(4e5);
  EXPECT_EQ(observer.estimate(), 4e5);
  // The learnt 100 Pa a period carries on: one period later the estimate has risen by it.
  EXPECT_NEAR(observer.Update(4e5 + 100.0, 0.0), 4e5 + 100.0, 1.0);
}

}  // namespace
}  // namespace nhms
