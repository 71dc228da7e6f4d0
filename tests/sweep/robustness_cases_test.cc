// The robustness cases of docs/control.md (config/sweeps/robustness.yaml: the 15 public ones and
// realistic sensors), run for casc-lugre, casc and casc-ff with the shipped config: every run
// stable as docs/control.md defines it, none worse over 0-9 s than the worst case before the
// projection (M x4, 1.19e-3 m), casc-ff none worse than 4.0e-4 m (issue 25), and pi's known limit
// cycle from M x2 on reported as unstable; the
// corners of the box, two at a time and all six at once (config/sweeps/box_corners.yaml).

#include <algorithm>
#include <string>
#include <thread>

#include <gtest/gtest.h>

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
    EXPECT_EQ(row.stable, true) << which;
    EXPECT_EQ(row.saturated_share, 0.0) << which;
    EXPECT_LE(Mpa(row, "0-9"), 1.19e-3) << which;
    EXPECT_LE(Mpa(row, "9-11"), 1.2e-4) << which;
    // Issue 25's worst case for the variant that tracks within 6.0e-5 m: casc-ff, its L2 raised
    // on a heavy load (M x4: 3.7e-4 m as built, 5.6e-4 with L2 at 70).
    if (row.controller == "casc-ff") {
      EXPECT_LE(Mpa(row, "0-9"), 4.0e-4) << which;
    }
  }
}

// The corners of the box where two cases push the pressure loop the same way, and the points
// between and beyond it (config/sweeps/corners.yaml, between_and_beyond.yaml): casc-lugre and
// casc, whose PID follows the estimated pressure-loop gain and spool lag, stay stable on all of
// them, and so does casc-ff, which shares the estimate.
TEST(RobustnessCases, TheCascadesAreStableOnTheBoxCornersAndBeyond) {
  for (const char* file :
       {"/config/sweeps/corners.yaml", "/config/sweeps/between_and_beyond.yaml"}) {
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
      EXPECT_EQ(row.stable, true) << which;
      EXPECT_EQ(row.saturated_share, 0.0) << which;
    }
  }
}

// The 64 corners of the box in mass, stiffness, beta, K_v, spool bandwidth and p_S at once:
// casc and casc-ff stable on every one, casc-lugre on all but four with M x4 and the spool at
// half speed, where it rings through the first steps (docs/control.md). With beta1_hat's box at
// [0.2, 3] and L1 not scheduled on the estimated beta, casc-lugre lost eleven, casc one and
// casc-ff ten, judged on the last 0.5 s alone.
TEST(RobustnessCases, TheCascadesAreStableOnEverySixWayCorner) {
  SweepSpec spec = LoadSweepSpec(std::string(NHMS_SOURCE_DIR) + "/config/sweeps/box_corners.yaml");
  spec.controllers = {"casc-lugre", "casc", "casc-ff"};
  const std::vector<SweepRun> runs = PlanRuns(spec, 0);
  ASSERT_EQ(runs.size(), 64u * 3);
  const ControllerConfig config = LoadControllerConfig(spec.controller_config_path);
  const std::vector<SweepRow> rows =
      RunLocally(runs, config, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  int unstable = 0;
  for (const SweepRow& row : rows) {
    const std::string which = row.controller + " on " + row.case_name;
    EXPECT_TRUE(row.fault.empty()) << which << ": " << row.fault;
    const bool known_ringing = row.controller == "casc-lugre" &&
                               row.case_name.rfind("mass x4,", 0) == 0 &&
                               row.case_name.find("spool_omega x0.5") != std::string::npos;
    if (!known_ringing) {
      EXPECT_EQ(row.stable, true) << which << ": " << row.stability;
    }
    unstable += row.stable != true;
  }
  EXPECT_LE(unstable, 4);
}

}  // namespace
}  // namespace nhms
