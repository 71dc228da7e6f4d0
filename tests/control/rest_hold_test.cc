// The cascades at rest (issue 25, docs/control.md "Quiet at rest"): a load held 20 s at 5 mm and
// at -20 mm, the return to r = 0 after a step of 0.1, 0.2 or 0.5 mm, and the same holds, a hold at
// r = 0 and the return with the realistic sensors, each judged from 2 s after the reference
// stopped: u peak to peak and max |y - r|, in process on the real plant. Before the hold (config
// casc.rest_hold) casc stopped 33 um off at 5 and -20 mm and 20 um off after the return, and with
// the realistic sensors every cascade moved u by 0.44-0.49 V at r = 0; before the overlap's step
// (rest_hold. overlap_blend) casc-lugre and casc-ff stick-slipped after the return, 0.42 V and
// 14-19 um; before the observer and the difference velocity (rest_hold.pressure_observer_rate,
// difference_velocity) the realistic sensors' noise moved a held load 40-62 um.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/control/config_overrides.h"
#include "nhms/control/controller_config.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/nodes/control_node.h"
#include "nhms/plant/plant.h"

#include "support/temp_dir.h"

namespace nhms {
namespace {

const std::string kModel = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";
const std::string kConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";
using Kind = ParameterOverride::Kind;
// The robustness sweep's realistic sensors (config/sweeps/robustness.yaml).
const PlantOverrides kRealisticSensors = {{"sensor_position_quantum", Kind::kValue, 1e-6},
                                          {"sensor_velocity_std", Kind::kValue, 1e-3},
                                          {"sensor_pressure_std", Kind::kValue, 5e3}};

struct AtRest {
  double u_peak_to_peak = 0;  // V
  double max_error = 0;       // m, max |y - r|
};

// `rows` a scenario file's rows after its header; the figures over [from, from + 20 s].
AtRest RunAtRest(const std::string& controller, const std::string& rows, double from,
                 const PlantOverrides& overrides = {},
                 const std::vector<std::string>& config_overrides = {}) {
  const test::TempDir dir;
  const std::string scenario = dir.Write("scenario.csv", "t,r\n" + rows);
  const auto plant = Plant::FromFile(kModel, overrides);
  const auto node =
      MakeControlNode(controller, scenario, LoadControllerConfig(kConfig, config_overrides));
  ClosedLoopOptions options;
  options.duration_s = node->scenario().duration();
  const RunTrace trace = RunClosedLoop(*plant, *node, options);
  double u_low = 1e9, u_high = -1e9;
  AtRest rest;
  for (const TraceSample& s : trace.samples) {
    if (s.sensor.t < from - 1e-9 || s.sensor.t > from + 20 + 1e-9) continue;
    u_low = std::min(u_low, s.controller.u);
    u_high = std::max(u_high, s.controller.u);
    rest.max_error =
        std::max(rest.max_error, std::fabs(s.sensor.y - node->scenario().RawReference(s.sensor.t)));
  }
  rest.u_peak_to_peak = u_high - u_low;
  return rest;
}

class RestHold : public ::testing::TestWithParam<std::string> {};

TEST_P(RestHold, HoldsFiveAndMinusTwentyMillimetresStill) {
  for (const double target : {5e-3, -20e-3}) {
    const std::string r = std::to_string(target);
    const AtRest rest = RunAtRest(GetParam(), "0,0\n1," + r + "\n23," + r + "\n", 3);
    EXPECT_LE(rest.u_peak_to_peak, 0.1) << GetParam() << " at " << target << " m";
    EXPECT_LE(rest.max_error, 10e-6) << GetParam() << " at " << target << " m";
  }
}

TEST_P(RestHold, ReturnsToZeroAfterASmallStepAndRests) {
  for (const char* step : {"1e-4", "2e-4", "5e-4"}) {
    const AtRest rest = RunAtRest(GetParam(), std::string("0,0\n1,") + step + "\n3,0\n25,0\n", 5);
    EXPECT_LE(rest.u_peak_to_peak, 0.1) << GetParam() << " after " << step << " m";
    EXPECT_LE(rest.max_error, 10e-6) << GetParam() << " after " << step << " m";
  }
}

// With the realistic sensors: held at 5 and -20 mm (the spool at its overlap's edge, feeding the
// leakage), at r = 0 (inside its overlap) and back at 0 after 0.2 mm.
constexpr const char* kRestRows[] = {"0,0\n1,5e-3\n23,5e-3\n", "0,0\n1,-20e-3\n23,-20e-3\n",
                                     "0,0\n22,0\n", "0,0\n1,2e-4\n3,0\n25,0\n"};
constexpr double kRestFrom[] = {3, 3, 2, 5};  // s, 2 s after the reference stopped

TEST_P(RestHold, HoldsAndReturnsWithRealisticSensors) {
  for (int i = 0; i < 4; ++i) {
    const AtRest rest = RunAtRest(GetParam(), kRestRows[i], kRestFrom[i], kRealisticSensors);
    EXPECT_LE(rest.u_peak_to_peak, 0.2) << GetParam() << " on " << kRestRows[i];
    EXPECT_LE(rest.max_error, 30e-6) << GetParam() << " on " << kRestRows[i];
  }
}

// What holds the loaded rows: without the observer and the difference velocity the sensors'
// noise drives the load past the bound (measured 44-62 um, at 5 and -20 mm).
TEST(RestHoldWithoutTheEstimates, TheRealisticSensorsMoveAHeldLoad) {
  const std::vector<std::string> off = {"casc.rest_hold.pressure_observer_rate=0",
                                        "casc.rest_hold.difference_velocity=0"};
  const AtRest rest = RunAtRest("casc", kRestRows[1], kRestFrom[1], kRealisticSensors, off);
  EXPECT_GT(rest.max_error, 30e-6);
}

INSTANTIATE_TEST_SUITE_P(EveryCascade, RestHold, ::testing::Values("casc-lugre", "casc", "casc-ff"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace nhms
