// The closed loop on the real plant, in process: the paper scenario's figures of merit as a
// regression against the bounds of issue 3, determinism, and `stable` telling a limit cycle.

#include "nhms/experiment/closed_loop.h"

#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "nhms/control/cascade_controller.h"
#include "nhms/control/config_overrides.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/control/feedforward_cascade_controller.h"
#include "nhms/control/figures_of_merit.h"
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
    it = cache
             .emplace(key, Summarize(RunPaper(controller, ideal_inner_loop),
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

// docs/results.md's table (scripts/run-paper --results), each MPA within 10 % either way, and
// each APA where the table gives one; where it shows ~0 (below a tenth of the RMS,
// figures_of_merit.h) the run's APA must stay there: a mean that small is the residue of an
// error swinging both ways, and 10 % of it says nothing. A change that makes any controller
// better or worse by more than that must regenerate the table.
constexpr double kNoBias = 0;  // the table's ~0
struct ResultsFigures {
  const char* controller;
  bool ideal_inner_loop;
  double mpa_0_9, apa_0_9, mpa_9_11, apa_9_11;  // m
};
constexpr ResultsFigures kResults[] = {
    {"casc-lugre", false, 1.631e-04, kNoBias, 1.743e-05, kNoBias},
    {"casc", false, 1.707e-04, kNoBias, 2.099e-05, 1.104e-05},
    {"pi", false, 1.470e-03, kNoBias, 1.148e-04, kNoBias},
    {"casc-ff", false, 5.848e-05, kNoBias, 1.899e-05, kNoBias},
    {"casc-lugre", true, 7.232e-05, kNoBias, 7.513e-06, 6.960e-06},
    {"casc", true, 1.272e-04, kNoBias, 1.409e-05, 1.315e-05},
};

TEST(PaperScenario, EveryControllerMatchesTheResultsWithin10Percent) {
  for (const ResultsFigures& f : kResults) {
    const RunSummary& run = Paper(f.controller, f.ideal_inner_loop);
    const std::string which =
        std::string(f.controller) + (f.ideal_inner_loop ? " (ideal inner loop)" : "");
    for (const auto& [label, mpa, apa] :
         {std::tuple{"0-9", f.mpa_0_9, f.apa_0_9}, std::tuple{"9-11", f.mpa_9_11, f.apa_9_11}}) {
      const WindowMetrics& measured = Window(run, label);
      EXPECT_NEAR(measured.mpa, mpa, 0.1 * mpa) << which << " " << label;
      if (apa == kNoBias) {
        EXPECT_FALSE(ApaIsMeaningful(measured)) << which << " " << label << ": " << measured.apa;
      } else {
        EXPECT_NEAR(measured.apa, apa, 0.1 * apa) << which << " " << label;
      }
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

// casc-ff's feed-forward (docs/control.md "casc-ff") closes most of the inner-loop lag: it asks
// for the flow needed a spool lag ahead, and tracks within issue 25's MPA 0-9 <= 6.0e-5 m at
// 200 Hz on the real inner loop (issue 13's was 1.0e-4), below casc-lugre on its ideal inner
// loop, never saturated. With casc_ff.feedforward_lead 0 it is 9.3e-5 m.
TEST(PaperScenario, CascFfMeetsTheAccuracyOfIssue25) {
  const RunSummary& ff = Paper("casc-ff", false);
  EXPECT_LE(Window(ff, "0-9").mpa, 6.0e-5);
  EXPECT_LE(Window(ff, "0-9").mpa, Window(Paper("casc-lugre", true), "0-9").mpa);
  EXPECT_LT(ff.u_max_abs, 10.0);
  EXPECT_EQ(ff.saturated_share, 0.0);
}

// The seed's claim for friction compensation is a smaller bias. With the bias estimate in both
// variants both means are near zero and their ratio is noise (docs/control.md "The bias"; the
// casc/casc-lugre APA ratio the tuning history records met its bound by chance), so what is
// asserted is each controller's APA 0-9 against its own MPA, with a margin on either side: the
// shipped config measures casc-lugre 0.01 % (1.8e-8 of 1.631e-4 m) and casc 1.9 % (3.19e-6 of
// 1.707e-4 m), far and 2.7x inside their bounds; with the bias estimate off
// (--set casc.adaptation.gains.bias=0) they read 28 % and 46 %, 28x and 9x beyond them.
struct BiasBound {
  const char* controller;
  double apa_share;  // of MPA 0-9
};
constexpr BiasBound kBiasBounds[] = {{"casc-lugre", 0.01}, {"casc", 0.05}};

double ApaShare(const RunSummary& run) { return Window(run, "0-9").apa / Window(run, "0-9").mpa; }

TEST(PaperScenario, BothCascadesTrackWithoutBias) {
  for (const BiasBound& b : kBiasBounds) {
    EXPECT_LE(ApaShare(Paper(b.controller, false)), b.apa_share) << b.controller;
  }
}

// The bounds can fail: the same cascades without their bias estimate end far beyond them.
TEST(PaperScenario, WithoutTheBiasEstimateBothCascadesBreakTheirBiasBound) {
  const auto config = LoadControllerConfig(kConfig, {"casc.adaptation.gains.bias=0"});
  for (const BiasBound& b : kBiasBounds) {
    const auto plant = Plant::FromFile(kModel);
    const auto node = MakeControlNode(b.controller, "paper", config);
    ClosedLoopOptions options;
    options.duration_s = 12.0;
    const RunSummary run =
        Summarize(RunClosedLoop(*plant, *node, options), plant->parameters().u_max, PaperWindows());
    EXPECT_GE(ApaShare(run), 5 * b.apa_share) << b.controller;
  }
}

TEST(PaperScenario, EveryControllerStaysStable) {
  for (const std::string& name : ControllerNames()) {
    const RunSummary& run = Paper(name, false);
    EXPECT_EQ(run.stable, true) << name;
    EXPECT_LE(run.saturated_share, 0.01) << name;
    EXPECT_GT(run.u_max_abs, 0.5) << name << " never drove the valve";
    EXPECT_DOUBLE_EQ(run.sim_time_s, 12.0) << name;
  }
}

TEST(PaperScenario, IdealInnerLoopGivesTheOuterLoopAlone) {
  const RunSummary& ideal = Paper("casc-lugre", true);
  EXPECT_EQ(ideal.stable, true);
  // The real inner loop can only add error to what the outer loop leaves.
  EXPECT_LE(Window(ideal, "0-9").mpa, Window(Paper("casc-lugre", false), "0-9").mpa);
}

// casc's gain estimator (docs/control.md "Inner loop: the gain it knows") on the real plant at
// beta x1.5 with K_v x1.4, where the pressure loop's gain is 2.1 x nominal and the fixed PID
// limit-cycles: the estimate lands near the true gain and the run is stable.
// The paper scenario, 12 s in process, on the plant with `overrides`; the node is kept, so that a
// test can look into its controller.
struct PaperRun {
  std::unique_ptr<ControlNode> node;
  RunSummary summary;
};
PaperRun PaperOn(const std::string& controller, const PlantOverrides& overrides) {
  const auto plant = Plant::FromFile(kModel, overrides);
  PaperRun run{MakeControlNode(controller, "paper", LoadControllerConfig(kConfig)), {}};
  ClosedLoopOptions options;
  options.duration_s = 12.0;
  run.summary = Summarize(RunClosedLoop(*plant, *run.node, options), plant->parameters().u_max,
                          PaperWindows());
  return run;
}

TEST(PaperScenario, CascEstimatesAHigherPressureLoopGainAndStaysStable) {
  const PaperRun stiff =
      PaperOn("casc-lugre", {{"bulk_modulus", ParameterOverride::Kind::kFactor, 1.5},
                             {"flow_gain", ParameterOverride::Kind::kFactor, 1.4}});
  EXPECT_EQ(stiff.summary.stable, true);
  EXPECT_EQ(stiff.summary.saturated_share, 0.0);
  const auto& casc = dynamic_cast<const CascadeController&>(stiff.node->controller());
  // 2.03 and 1.45 as built: within 10 % of beta K_v x2.1 and beta x1.5.
  EXPECT_NEAR(casc.gain_estimator().gain_ratio(), 2.1, 0.1 * 2.1);
  EXPECT_NEAR(casc.gain_estimator().bulk_ratio(), 1.5, 0.1 * 1.5);
}

// casc-ff's mass estimate (load_mass_estimator.h) on four times the mass: it finds the load
// heavy, raises L2 to its heavy_load value, and tracks within issue 25's worst-case bound of
// 4.0e-4 m (5.6e-4 with L2 at 70). The estimate is of M A* / A over M*, on the controller's area
// 1.1 A and mass 0.9 M: 4 x 1.1 / 0.9 = 4.89 here (4.66 as built), 1.22 on the nominal plant
// (1.03 as built: friction the model's tanh does not fit weighs more on a light load), which
// stays below the schedule's 1.5.
TEST(PaperScenario, CascFfFindsAHeavyLoadAndRaisesL2) {
  const PaperRun heavy = PaperOn("casc-ff", {{"mass", ParameterOverride::Kind::kFactor, 4}});
  EXPECT_EQ(heavy.summary.stable, true);
  EXPECT_LE(Window(heavy.summary, "0-9").mpa, 4.0e-4);
  const auto mass_ratio = [](const PaperRun& run) {
    return dynamic_cast<const FeedforwardCascadeController&>(run.node->controller())
        .mass_estimator()
        .mass_ratio();
  };
  EXPECT_NEAR(mass_ratio(heavy), 4 * 1.1 / 0.9, 0.1 * 4 * 1.1 / 0.9);
  EXPECT_LT(mass_ratio(PaperOn("casc-ff", {})), 1.5);
}

// pi on twice the mass limit-cycles at 6-8.5 V (it does from M x1.6 on) without saturating the
// valve: a run that is not stable, though its |u| stays below u_max.
TEST(PaperScenario, PiOnTwiceTheMassLimitCyclesAndIsNotStable) {
  const test::TempDir dir;
  const auto heavy = Plant::FromFile(dir.Write(
      "heavy.xml", test::Replace(test::DefaultModelText(), "mass=\"41\"", "mass=\"82\"")));
  const auto node = MakeControlNode("pi", "paper", LoadControllerConfig(kConfig));
  ClosedLoopOptions options;
  options.duration_s = 12.0;
  const RunSummary run =
      Summarize(RunClosedLoop(*heavy, *node, options), heavy->parameters().u_max, PaperWindows());
  EXPECT_EQ(run.stable, false) << "|u| max " << run.u_max_abs << " V, saturated "
                               << run.saturated_share;
  EXPECT_EQ(Paper("pi", false).stable, true);
}

// A double's bits: -0 and 0 differ, NaN equals itself.
std::uint64_t Bits(double x) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

TEST(PaperScenario, TheSameRunTwiceIsBitIdentical) {
  const RunTrace a = RunPaper("casc-lugre", false);
  const RunTrace b = RunPaper("casc-lugre", false);
  ASSERT_EQ(a.samples.size(), 2400u);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const TraceSample& x = a.samples[k];
    const TraceSample& y = b.samples[k];
    for (const auto field : {&SensorSample::t, &SensorSample::y, &SensorSample::v,
                             &SensorSample::p_a, &SensorSample::p_b}) {
      ASSERT_EQ(Bits(x.sensor.*field), Bits(y.sensor.*field)) << "sample " << k;
    }
    ASSERT_EQ(x.controller.u, y.controller.u) << "sample " << k;
    ASSERT_EQ(x.controller.p_l_desired, y.controller.p_l_desired) << "sample " << k;
  }
}

}  // namespace
}  // namespace nhms
