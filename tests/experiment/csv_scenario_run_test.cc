// The shipped scenario files in process: config/scenarios/steps.csv (0 -> 45 -> 5 -> -40 -> 0 mm,
// 2 s each): every controller stable, each step settled after 1 s (support/steps_scenario.h);
// config/scenarios/ramp.csv (linear rows: 20 mm/s up, held, down): tracked.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/figures/run_summary.h"
#include "nhms/nodes/control_node.h"
#include "nhms/plant/plant.h"

#include "support/steps_scenario.h"

namespace nhms {
namespace {

const std::string kModel = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";
const std::string kConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";
const std::string kSteps = std::string(NHMS_SOURCE_DIR) + "/config/scenarios/steps.csv";
const std::string kRamp = std::string(NHMS_SOURCE_DIR) + "/config/scenarios/ramp.csv";

using test::kSettlingTime;
using test::kStepTimes;

class StepsFile : public ::testing::TestWithParam<std::string> {};

TEST_P(StepsFile, IsStableAndSettlesEveryStepInOneSecond) {
  const ControllerConfig config = LoadControllerConfig(kConfig);
  const auto plant = Plant::FromFile(kModel);
  const auto node = MakeControlNode(GetParam(), kSteps, config);
  const Scenario& scenario = node->scenario();
  ASSERT_DOUBLE_EQ(scenario.duration(), 10.0);
  ClosedLoopOptions options;
  options.duration_s = scenario.duration();
  const RunTrace trace = RunClosedLoop(*plant, *node, options);
  ASSERT_EQ(trace.samples.size(), 2000u);

  const RunSummary summary =
      Summarize(trace, plant->parameters().u_max,
                DefaultWindows(scenario.own_windows(), {0.0, scenario.duration()}));
  EXPECT_EQ(summary.stable, true) << GetParam() << ": saturated " << summary.saturated_share;
  ASSERT_EQ(summary.windows.size(), 1u);
  EXPECT_EQ(summary.windows[0].first.label, "0-10");
  EXPECT_EQ(summary.windows[0].second.samples, 2000);

  for (std::size_t i = 0; i + 1 < std::size(kStepTimes); ++i) {
    const double from = kStepTimes[i] + kSettlingTime, to = kStepTimes[i + 1];
    double worst = 0;
    for (const TraceSample& s : trace.samples) {
      if (s.sensor.t < from - 1e-9 || s.sensor.t >= to - 1e-9) continue;
      worst = std::max(worst, std::fabs(s.sensor.y - scenario.RawReference(s.sensor.t)));
    }
    EXPECT_LE(worst, test::SettledWithin(GetParam()))
        << GetParam() << ": max |y - r| over [" << from << ", " << to << ") s";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryController, StepsFile, ::testing::ValuesIn(ControllerNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// A file of five rows ramps: the filtered reference climbs at the ramp's 20 mm/s, not in
// steps, the load follows it within half a millimetre mid-ramp and holds 20 mm at the end of
// the hold (measured: casc-lugre 0.25 mm, pi 0.07 mm, casc-ff 0.18 mm mid-ramp).
class RampFile : public ::testing::TestWithParam<std::string> {};

TEST_P(RampFile, TheReferenceRampsAndTheLoadFollows) {
  const ControllerConfig config = LoadControllerConfig(kConfig);
  const auto plant = Plant::FromFile(kModel);
  const auto node = MakeControlNode(GetParam(), kRamp, config);
  ClosedLoopOptions options;
  options.duration_s = node->scenario().duration();
  ASSERT_DOUBLE_EQ(options.duration_s, 5.0);
  const RunTrace trace = RunClosedLoop(*plant, *node, options);
  const RunSummary summary =
      Summarize(trace, plant->parameters().u_max,
                DefaultWindows(node->scenario().own_windows(), {0.0, options.duration_s}));
  EXPECT_EQ(summary.stable, true) << GetParam();
  EXPECT_DOUBLE_EQ(node->scenario().RawReference(0.5), 0.01);  // halfway up the first ramp
  int mid_ramp = 0;
  for (const TraceSample& s : trace.samples) {
    const double t = s.sensor.t;
    const bool up = t >= 0.5 && t < 1.0, down = t >= 3.5 && t < 4.0;
    if (up || down) {
      ++mid_ramp;
      EXPECT_NEAR(s.controller.reference.dy, up ? 0.02 : -0.02, 1e-6) << "t = " << t;
      EXPECT_LE(std::fabs(s.tracking_error()), 0.5e-3) << GetParam() << " at t = " << t;
    }
    if (t >= 2.5 && t < 3.0) {
      EXPECT_NEAR(s.sensor.y, 0.02, 0.01e-3) << "t = " << t;
    }
  }
  EXPECT_EQ(mid_ramp, 200);
}

INSTANTIATE_TEST_SUITE_P(Controllers, RampFile, ::testing::Values("casc-lugre", "pi", "casc-ff"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace nhms
