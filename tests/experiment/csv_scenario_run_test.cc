// The shipped scenario file config/scenarios/steps.csv (0 -> 45 -> 5 -> -40 -> 0 mm, 2 s each)
// in process: every controller stable, each step settled after 1 s (support/steps_scenario.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "nhms/nodes/control_node.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/controller_factory.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/figures/run_summary.h"
#include "nhms/plant/plant.h"
#include "support/steps_scenario.h"

namespace nhms {
namespace {

const std::string kModel = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";
const std::string kConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";
const std::string kSteps = std::string(NHMS_SOURCE_DIR) + "/config/scenarios/steps.csv";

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
      Summarize(trace, plant->parameters().u_max, scenario.windows(scenario.duration()));
  EXPECT_TRUE(summary.stable) << GetParam() << ": saturated " << summary.saturated_share;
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
    EXPECT_LE(worst, test::SettledWithin(GetParam())) << GetParam() << ": max |y - r| over [" << from << ", "
                                     << to << ") s";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryController, StepsFile, ::testing::ValuesIn(ControllerNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace nhms
