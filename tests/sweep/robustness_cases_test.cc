// The robustness cases of docs/control.md (config/sweeps/robustness.yaml: the 15 public ones and
// realistic sensors), run for casc-lugre, casc and casc-ff with the shipped config: every run
// stable as docs/control.md defines it, none worse over 0-9 s than the worst case before the projection
// (M x4, 1.19e-3 m), and pi's known limit cycle from M x2 on reported as unstable; the corners
// of the box, two at a time and all six at once (config/sweeps/box_corners.yaml).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

#include "nhms/control/controller_config.h"
#include "nhms/sweep/local_engine.h"
#include "nhms/sweep/sweep_plan.h"
#include "nhms/sweep/sweep_spec.h"

namespace nhms {
namespace {

const std::string kSpec = std::string(NHMS_SOURCE_DIR) + "/config/sweeps/robustness.yaml";

double Mpa(const SweepRow& row, const std::string& window) {
  for (const auto& [label, metrics] : row.windows) {
    if (label == window) return metrics.mpa;
  }
  ADD_FAILURE() << "no window " << window;
  return 0;
}

TEST(RobustnessCases, TheCascadesAreStableOnEveryCaseAndPiSaysWhereItIsNot) {
  const SweepSpec spec = LoadSweepSpec(kSpec);
  ASSERT_EQ(spec.cases.size(), 16u);  // 15 public cases and realistic sensors
  const std::vector<SweepRun> runs = PlanRuns(spec, 0);
  const ControllerConfig config = LoadControllerConfig(spec.controller_config_path);
  const std::vector<SweepRow> rows =
      RunLocally(runs, config, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  ASSERT_EQ(rows.size(), 16u * 4);
  for (const SweepRow& row : rows) {
    const std::string which = row.controller + " on " + row.case_name;
    EXPECT_TRUE(row.fault.empty()) << which << ": " << row.fault;
    if (row.controller == "pi") {
      const bool heavy = row.case_name == "M x2" || row.case_name == "M x4";
      EXPECT_EQ(row.stable, !heavy) << which;  // a limit cycle at 6-8 V from M x1.6 on
      continue;
    }
    EXPECT_TRUE(row.stable) << which;
    EXPECT_EQ(row.saturated_share, 0.0) << which;
    EXPECT_LE(Mpa(row, "0-9"), 1.19e-3) << which;
    EXPECT_LE(Mpa(row, "9-11"), 1.2e-4) << which;
  }
}

// The corners of the box where two cases push the pressure loop the same way, and the points
// between and beyond it (config/sweeps/corners.yaml, between_and_beyond.yaml): casc-lugre and
// casc, whose PID follows the estimated pressure-loop gain and spool lag, stay stable on all of
// them, and so does casc-ff, which shares the estimate.
TEST(RobustnessCases, TheCascadesAreStableOnTheBoxCornersAndBeyond) {
  for (const char* file : {"/config/sweeps/corners.yaml", "/config/sweeps/between_and_beyond.yaml"}) {
    SweepSpec spec = LoadSweepSpec(std::string(NHMS_SOURCE_DIR) + file);
    spec.controllers = {"casc-lugre", "casc", "casc-ff"};
    const std::vector<SweepRun> runs = PlanRuns(spec, 0);
    const ControllerConfig config = LoadControllerConfig(spec.controller_config_path);
    const std::vector<SweepRow> rows = RunLocally(
        runs, config, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    ASSERT_EQ(rows.size(), spec.cases.size() * 3) << file;
    for (const SweepRow& row : rows) {
      const std::string which = row.controller + " on " + row.case_name;
      EXPECT_TRUE(row.fault.empty()) << which << ": " << row.fault;
      EXPECT_TRUE(row.stable) << which;
      EXPECT_EQ(row.saturated_share, 0.0) << which;
    }
  }
}

double Parameter(const SweepRow& row, const std::string& name) {
  for (const auto& [key, value] : row.parameters) {
    if (key == name) return value;
  }
  ADD_FAILURE() << row.case_name << ": no parameter " << name;
  return 0;
}

// The two corners of config/sweeps/box_corners.yaml (each with k x0.5 and x2) where a cascade
// may lose stability (docs/control.md "Inner loop: the gain it knows"): the slowest plant of the
// box, and the lightest load on the softest oil with the strongest valve. The config's nominal
// plant is the model's.
bool IsAKnownLostCorner(const SweepRow& row, const ControllerConfig& config) {
  const auto is = [&](const char* name, double value) {
    return std::abs(Parameter(row, name) / value - 1) < 1e-6;
  };
  const HydraulicDesign& h = config.hydraulics;
  const bool soft_oil = is("bulk_modulus", 0.5 * h.bulk_modulus);
  const bool slowest = is("mass", 4 * config.nominal.mass) && soft_oil &&
                       is("flow_gain", 0.7 * h.flow_gain) &&
                       is("spool_omega", 0.5 * config.spool.omega) &&
                       is("supply_pressure", 70e5);
  const bool lightest = is("mass", 0.5 * config.nominal.mass) && soft_oil &&
                        is("flow_gain", 1.4 * h.flow_gain) && is("spool_omega", config.spool.omega) &&
                        is("supply_pressure", 140e5);
  return slowest || lightest;
}

// The 64 corners of the box in mass, stiffness, beta, K_v, spool bandwidth and p_S at once:
// casc-lugre, casc and casc-ff stable on every one but the four above. With beta1_hat's box at
// [0.2, 3] casc-lugre lost eight more, all with M x4 and k x0.5.
TEST(RobustnessCases, TheCascadesAreStableOnTheSixWayCornersButTheTwoNamed) {
  SweepSpec spec = LoadSweepSpec(std::string(NHMS_SOURCE_DIR) + "/config/sweeps/box_corners.yaml");
  spec.controllers = {"casc-lugre", "casc", "casc-ff"};
  const std::vector<SweepRun> runs = PlanRuns(spec, 0);
  ASSERT_EQ(runs.size(), 64u * 3);
  const ControllerConfig config = LoadControllerConfig(spec.controller_config_path);
  const std::vector<SweepRow> rows =
      RunLocally(runs, config, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  ASSERT_EQ(rows.size(), 64u * 3);
  int known = 0;
  for (const SweepRow& row : rows) {
    if (IsAKnownLostCorner(row, config)) {
      ++known;
      continue;
    }
    EXPECT_TRUE(row.stable) << row.controller << " on " << row.case_name;
  }
  EXPECT_EQ(known, 4 * 3);  // the two corners, with k x0.5 and x2, for each controller
}

}  // namespace
}  // namespace nhms
