// The linear pressure loop against the plant itself: MuJoCo steps the valve and chambers with the
// PID in the loop, the load made 1e5 times heavier so that it keeps its velocity (the held load of
// the analysis), about a trimmed operating point.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/analysis/discrete_pid_model.h"
#include "nhms/analysis/loop_margins.h"
#include "nhms/analysis/pressure_loop_model.h"
#include "nhms/analysis/pressure_plant_linearisation.h"
#include "nhms/analysis/step_figures.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/pressure_pid.h"

namespace nhms::test {
namespace {

constexpr double kHeavy = 1e5;    // x the load's mass
constexpr double kStepPa = 2e4;   // 0.2 bar: small against the 7 bar of the point
constexpr int kStepSamples = 30;  // 150 ms; the load travels 15 mm at 0.1 m/s

struct Fixture {
  std::unique_ptr<Plant> plant;
  ControllerConfig config;
  PressureOperatingPoint op;
  LinearPressurePlant linear;
};

Fixture Make() {
  Fixture f;
  f.plant = Plant::FromFile(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml",
                            {{"mass", ParameterOverride::Kind::kFactor, kHeavy}});
  f.config = LoadControllerConfig(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
  // Mid-sine-like: moving at 0.1 m/s against 7 bar, starting 15 mm below mid-stroke.
  f.op = TrimPressureLoop(f.plant->parameters(), "step", -0.015, 0.1, 7e5);
  f.linear = LinearisePressurePlant(*f.plant, f.op);
  return f;
}

// p_L - p_L0 at t_0 .. t_n, p_Ld stepped by `step` at t_0, PID gains x `scale`, in MuJoCo.
std::vector<double> Simulate(Fixture& f, double step, int n, double scale = 1) {
  PlantState s;
  s.y = f.op.y;
  s.v = f.op.v;
  s.x_v = f.op.x_v;
  s.p_a = f.op.p_a;
  s.p_b = f.op.p_b;
  f.plant->SetState(s);
  PressurePidGains gains = f.config.pressure_pid;
  gains.kp *= scale;
  gains.ki *= scale;
  gains.kd *= scale;
  PressurePid pid(gains, f.config.period);
  // The PID as run about the point: its integral would hold the steady voltage; the velocity
  // does not change, so its feedforward adds nothing.
  const double u_steady = f.op.x_v * f.plant->parameters().u_max;
  std::vector<double> p_l;
  for (int k = 0; k <= n; ++k) {
    const SensorSample sensor = f.plant->Sense();
    p_l.push_back(sensor.p_a - sensor.p_b - f.op.p_l);
    const double u = u_steady + pid.Update(f.op.p_l + step, sensor.p_a - sensor.p_b, 0);
    f.plant->AdvanceVoltage(u, f.config.period);
  }
  return p_l;
}

TEST(PressureLoopStep, TrimmedPointIsAnEquilibriumOfThePlant) {
  Fixture f = Make();
  const std::vector<double> held = Simulate(f, 0, kStepSamples);
  for (double dp : held) EXPECT_LT(std::abs(dp), 0.01 * kStepPa);
}

TEST(PressureLoopStep, LinearStepResponseMatchesMuJoCo) {
  // Tolerances: rise time 3 %, overshoot 2 percentage points, every sample 2 % of the step
  // (measured: 0.1 %, 0.2 points, 0.3 %).
  Fixture f = Make();
  const double T = f.config.period;
  const PressureLoopModel loop(f.linear, T, DiscretePidModel::Of(f.config.pressure_pid, T));
  const std::vector<double> predicted = loop.StepResponse(kStepPa, kStepSamples);
  const std::vector<double> simulated = Simulate(f, kStepPa, kStepSamples);
  const StepFigures p = StepFiguresOf(predicted, kStepPa, T);
  const StepFigures s = StepFiguresOf(simulated, kStepPa, T);
  ASSERT_FALSE(std::isnan(p.rise_time_s));
  EXPECT_NEAR(s.rise_time_s, p.rise_time_s, 0.03 * p.rise_time_s);
  EXPECT_NEAR(s.overshoot, p.overshoot, 0.02);
  EXPECT_GT(p.overshoot, 0.2);  // the shipped gains overshoot: a real comparison, not of two flats
  for (int k = 0; k <= kStepSamples; ++k) {
    EXPECT_NEAR(simulated[k], predicted[k], 0.02 * kStepPa) << "sample " << k;
  }
}

// The largest |p_L - p_Ld| over the second half of the run against the first half's.
double GrowthOf(const std::vector<double>& p_l, double step) {
  const std::size_t half = p_l.size() / 2;
  double early = 0, late = 0;
  for (std::size_t k = 5; k < p_l.size(); ++k) {
    (k < half ? early : late) = std::max(k < half ? early : late, std::abs(p_l[k] - step));
  }
  return late / early;
}

TEST(PressureLoopStep, GainMarginBracketsTheOnsetOfOscillationInMuJoCo) {
  // The PID's gains x 0.8 GM must ring down in the plant, x 1.25 GM must ring up.
  Fixture f = Make();
  const double T = f.config.period;
  const PressureLoopModel loop(f.linear, T, DiscretePidModel::Of(f.config.pressure_pid, T));
  const LoopMargins m = MarginsOf([&](double w) { return loop.OpenLoop(w); }, 1, loop.nyquist());
  ASSERT_GT(m.gain_margin, 1.2);
  const double step = 2e3;  // the growing case stays small over the run
  EXPECT_LT(GrowthOf(Simulate(f, step, 60, 0.8 * m.gain_margin), step), 0.5);
  EXPECT_GT(GrowthOf(Simulate(f, step, 60, 1.25 * m.gain_margin), step), 2);
}

}  // namespace
}  // namespace nhms::test
