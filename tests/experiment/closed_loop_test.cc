// The closed loop on the real plant, in process: the paper scenario's figures of merit as a
// regression against the bounds of issue 3, determinism, and `stable` telling a limit cycle.

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <string>

#include "nhms/control/cascade_controller.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/figures/run_summary.h"
#include "nhms/plant/plant.h"
#include "support/model_text.h"
#include "support/temp_dir.h"

namespace nhms {
namespace {

const std::string kModel = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";
const std::string kConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";

RunTrace RunPaper(const std::string& controller, bool ideal_inner_loop) {
  const auto plant = Plant::FromFile(kModel);
  const auto node = MakeControlNode(controller, "paper", LoadControllerConfig(kConfig));
  ClosedLoopOptions options;
  options.duration_s = 12.0;
  options.ideal_inner_loop = ideal_inner_loop;
  return RunClosedLoop(*plant, *node, options);
}

// One run per controller and inner loop for the whole file: each takes about half a second.
const RunSummary& Paper(const std::string& controller, bool ideal_inner_loop) {
  static std::map<std::pair<std::string, bool>, RunSummary> cache;
  const auto key = std::make_pair(controller, ideal_inner_loop);
  auto it = cache.find(key);
  if (it == cache.end()) {
    const auto plant = Plant::FromFile(kModel);
    it = cache.emplace(key, Summarize(RunPaper(controller, ideal_inner_loop),
                                      plant->parameters().u_max, PaperWindows()))
             .first;
  }
  return it->second;
}

const WindowMetrics& Window(const RunSummary& run, const std::string& label) {
  for (const auto& [window, metrics] : run.windows) {
    if (window.label == label) return metrics;
  }
  ADD_FAILURE() << "no window " << label;
  static WindowMetrics none;
  return none;
}

// The README's table (scripts/run-paper), each figure within 10 % either way: a change that
// makes any controller better or worse by more than that must update the README too.
struct ReadmeFigures {
  const char* controller;
  bool ideal_inner_loop;
  double mpa_0_9, apa_0_9, mpa_9_11, apa_9_11;  // m
};
constexpr ReadmeFigures kReadme[] = {
    {"casc-lugre", false, 1.662e-04, 2.867e-07, 2.596e-05, 6.367e-06},
    {"casc", false, 1.795e-04, 9.792e-07, 3.083e-05, 1.550e-05},
    {"pi", false, 1.470e-03, 6.836e-06, 1.148e-04, 2.810e-06},
    {"casc-ff", false, 9.787e-05, 2.670e-07, 1.782e-05, 1.286e-06},
    {"casc-lugre", true, 9.205e-05, 2.909e-06, 6.806e-06, 6.475e-06},
    {"casc", true, 1.484e-04, 9.647e-07, 1.947e-05, 1.329e-06},
};

TEST(PaperScenario, EveryControllerMatchesTheReadmeWithin10Percent) {
  for (const ReadmeFigures& f : kReadme) {
    const RunSummary& run = Paper(f.controller, f.ideal_inner_loop);
    const std::string which =
        std::string(f.controller) + (f.ideal_inner_loop ? " (ideal inner loop)" : "");
    const std::pair<double, double> checks[] = {{Window(run, "0-9").mpa, f.mpa_0_9},
                                                {Window(run, "0-9").apa, f.apa_0_9},
                                                {Window(run, "9-11").mpa, f.mpa_9_11},
                                                {Window(run, "9-11").apa, f.apa_9_11}};
    for (const auto& [measured, readme] : checks) {
      EXPECT_NEAR(measured, readme, 0.1 * readme) << which;
    }
    EXPECT_EQ(Window(run, "0-9").samples, 1800) << which;
    EXPECT_EQ(Window(run, "9-11").samples, 400) << which;
  }
}

TEST(PaperScenario, CascLugreMeetsTheAccuracyOfIssue9) {
  const RunSummary& run = Paper("casc-lugre", false);
  EXPECT_LE(Window(run, "0-9").mpa, 2.0e-4);  // the seed's Table 2, its plant: 3.90e-4
  EXPECT_LE(Window(run, "9-11").mpa, 6e-5);
  EXPECT_LT(run.u_max_abs, 10.0);  // never saturated on the nominal plant
}

// casc-ff's feed-forward (docs/control.md "casc-ff") closes part of the inner-loop lag: with
// it the outer loop runs at L1 = 140 (scheduled down on soft oil) and tracks within issue 13's
// MPA 0-9 <= 1.0e-4 m at 200 Hz on the real inner loop, better than casc-lugre, never saturated.
TEST(PaperScenario, CascFfMeetsTheAccuracyOfIssue13) {
  const RunSummary& ff = Paper("casc-ff", false);
  EXPECT_LE(Window(ff, "0-9").mpa, 1.0e-4);
  EXPECT_LE(Window(ff, "0-9").mpa, 0.9 * Window(Paper("casc-lugre", false), "0-9").mpa);
  EXPECT_LT(ff.u_max_abs, 10.0);
  EXPECT_EQ(ff.saturated_share, 0.0);
}

// The seed's claim, as issue 9 bounds it. With the bias estimate in both variants both means
// are near zero (casc-lugre 2.2e-8 m, casc 9.7e-7 m) and their ratio (0.022) is noise-level:
// neighbouring tunings give 0.6 to 2.5 (docs/control.md "The bias").
TEST(PaperScenario, FrictionCompensationHalvesTheBias) {
  EXPECT_LE(Window(Paper("casc-lugre", false), "0-9").apa,
            0.6 * Window(Paper("casc", false), "0-9").apa);
}

TEST(PaperScenario, EveryControllerStaysStable) {
  for (const std::string& name : ControllerNames()) {
    const RunSummary& run = Paper(name, false);
    EXPECT_TRUE(run.stable) << name;
    EXPECT_LE(run.saturated_share, 0.01) << name;
    EXPECT_GT(run.u_max_abs, 0.5) << name << " never drove the valve";
    EXPECT_DOUBLE_EQ(run.sim_time_s, 12.0) << name;
  }
}

TEST(PaperScenario, IdealInnerLoopGivesTheOuterLoopAlone) {
  const RunSummary& ideal = Paper("casc-lugre", true);
  EXPECT_TRUE(ideal.stable);
  // The real inner loop can only add error to what the outer loop leaves.
  EXPECT_LE(Window(ideal, "0-9").mpa, Window(Paper("casc-lugre", false), "0-9").mpa);
}

// casc's gain estimator (docs/control.md "Inner loop: the gain it knows") on the real plant at
// beta x1.5 with K_v x1.4, where the pressure loop's gain is 2.1 x nominal and the fixed PID
// limit-cycles: the estimate lands near the true gain and the run is stable.
TEST(PaperScenario, CascEstimatesAHigherPressureLoopGainAndStaysStable) {
  const PlantOverrides stiff = {{"bulk_modulus", ParameterOverride::Kind::kFactor, 1.5},
                                {"flow_gain", ParameterOverride::Kind::kFactor, 1.4}};
  const auto plant = Plant::FromFile(kModel, stiff);
  const auto node = MakeControlNode("casc-lugre", "paper", LoadControllerConfig(kConfig));
  ClosedLoopOptions options;
  options.duration_s = 12.0;
  const RunSummary run =
      Summarize(RunClosedLoop(*plant, *node, options), plant->parameters().u_max, PaperWindows());
  EXPECT_TRUE(run.stable);
  EXPECT_EQ(run.saturated_share, 0.0);
  const auto& casc = dynamic_cast<const CascadeController&>(node->controller());
  // 2.03 and 1.45 as built: within 10 % of beta K_v x2.1 and beta x1.5.
  EXPECT_NEAR(casc.gain_estimator().gain_ratio(), 2.1, 0.1 * 2.1);
  EXPECT_NEAR(casc.gain_estimator().bulk_ratio(), 1.5, 0.1 * 1.5);
}

// pi on twice the mass limit-cycles at 6-8.5 V (it does from M x1.6 on) without saturating the
// valve: a run that is not stable, though its |u| stays below u_max.
TEST(PaperScenario, PiOnTwiceTheMassLimitCyclesAndIsNotStable) {
  const test::TempDir dir;
  const auto heavy = Plant::FromFile(
      dir.Write("heavy.xml", test::Replace(test::DefaultModelText(), "mass=\"41\"", "mass=\"82\"")));
  const auto node = MakeControlNode("pi", "paper", LoadControllerConfig(kConfig));
  ClosedLoopOptions options;
  options.duration_s = 12.0;
  const RunSummary run =
      Summarize(RunClosedLoop(*heavy, *node, options), heavy->parameters().u_max, PaperWindows());
  EXPECT_FALSE(run.stable) << "|u| max " << run.u_max_abs << " V, saturated "
                           << run.saturated_share;
  EXPECT_TRUE(Paper("pi", false).stable);
}

TEST(PaperScenario, TheSameRunTwiceIsBitIdentical) {
  const RunTrace a = RunPaper("casc-lugre", false);
  const RunTrace b = RunPaper("casc-lugre", false);
  ASSERT_EQ(a.samples.size(), 2400u);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const TraceSample& x = a.samples[k];
    const TraceSample& y = b.samples[k];
    ASSERT_EQ(std::memcmp(&x.sensor, &y.sensor, sizeof x.sensor), 0) << "sample " << k;
    ASSERT_EQ(x.controller.u, y.controller.u) << "sample " << k;
    ASSERT_EQ(x.controller.p_l_desired, y.controller.p_l_desired) << "sample " << k;
  }
}

}  // namespace
}  // namespace nhms
