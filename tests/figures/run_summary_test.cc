// Summarize on synthetic traces: `stable` as docs/control.md "Stability, as judged" defines it, and
// windows without samples shown as missing, never as zeros.

#include "nhms/figures/run_summary.h"

#include <cmath>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "nhms/figures/run_report.h"

namespace nhms {
namespace {

constexpr double kPeriod = 0.005;
constexpr double kUMax = 10.0;
constexpr double kPi = 3.14159265358979323846;

// A 12 s run at 200 Hz whose error, voltage and desired pressure at t are given.
RunTrace Synthetic(
    const std::function<double(double)>& error, const std::function<double(double)>& u,
    const std::function<double(double)>& p_l_desired = [](double) { return 0.0; },
    bool ideal_inner_loop = false) {
  RunTrace trace;
  trace.controller = "test";
  trace.transport = "inproc";
  trace.ideal_inner_loop = ideal_inner_loop;
  for (int k = 0; k < 2400; ++k) {
    TraceSample s;
    s.sensor.t = s.controller.t = k * kPeriod;
    s.controller.reference.y = 0.001;
    s.sensor.y = 0.001 + error(s.sensor.t);
    s.controller.u = u(s.sensor.t);
    s.controller.p_l_desired = p_l_desired(s.sensor.t);
    trace.samples.push_back(s);
  }
  return trace;
}

// Settles: a decaying error and voltage, never saturated.
double Decaying(double t) { return 2e-3 * std::exp(-t); }

TEST(Stability, ASettledRunIsStable) {
  const RunSummary s = Summarize(Synthetic(Decaying, [](double t) { return 3.0 * std::exp(-t); }),
                                 kUMax, PaperWindows());
  EXPECT_EQ(s.stable, true);
  EXPECT_EQ(s.saturated_share, 0.0);
  EXPECT_DOUBLE_EQ(s.sim_time_s, 12.0);
}

TEST(Stability, ALimitCycleThatNeverSaturatesIsNotStable) {
  // 7 V at 10 Hz with half a millimetre of error: within every bound but the swing of u.
  const auto cycle = [](double t) { return 7.0 * std::sin(2 * kPi * 10 * t); };
  const auto small_error = [](double t) { return 5e-4 * std::sin(2 * kPi * 10 * t); };
  const RunSummary s = Summarize(Synthetic(small_error, cycle), kUMax, PaperWindows());
  EXPECT_EQ(s.saturated_share, 0.0);
  EXPECT_LT(s.u_max_abs, kUMax);
  EXPECT_EQ(s.stable, false);
}

TEST(Stability, OneSaturatedSampleInTheTailMakesItUnstable) {
  // t = 11.8 s is sample 2360, in the last 0.5 s.
  const auto spike = [](double t) { return std::round(t / kPeriod) == 2360 ? kUMax : 0.0; };
  const RunSummary s = Summarize(Synthetic(Decaying, spike), kUMax, PaperWindows());
  EXPECT_EQ(s.stable, false);
  EXPECT_DOUBLE_EQ(s.saturated_share, 1.0 / 2400);
  // The same spike before the tail (a large step may saturate for a while): stable.
  const auto early = [](double t) { return std::round(t / kPeriod) == 2000 ? kUMax : 0.0; };
  EXPECT_EQ(Summarize(Synthetic(Decaying, early), kUMax, PaperWindows()).stable, true);
}

TEST(Stability, ANonFiniteStateAnywhereMakesItUnstable) {
  const auto nan_once = [](double t) {
    return std::round(t / kPeriod) == 100 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  };
  EXPECT_EQ(Summarize(Synthetic(Decaying, nan_once), kUMax, PaperWindows()).stable, false);
}

TEST(Stability, AnIdealInnerLoopIsJudgedOnTheDesiredPressure) {
  // u reaches no valve there: a saturated u says nothing, a swinging p_Ld does.
  const auto saturated = [](double) { return kUMax; };
  const auto steady = [](double t) { return 1e6 + 1e4 * std::exp(-t); };
  const auto swinging = [](double t) { return 1e6 + 2e5 * std::sin(2 * kPi * 10 * t); };
  EXPECT_EQ(Summarize(Synthetic(Decaying, saturated, steady, true), kUMax, PaperWindows()).stable,
            true);
  EXPECT_EQ(Summarize(Synthetic(Decaying, saturated, swinging, true), kUMax, PaperWindows()).stable,
            false);
}

// The table's line of `window`.
std::string TableLine(const std::string& table, const std::string& window) {
  const std::size_t row = table.find(" " + window + " ");
  if (row == std::string::npos) return "";
  const std::size_t begin = table.rfind('\n', row) + 1;
  return table.substr(begin, table.find('\n', row) - begin);
}

TEST(Windows, AWindowTheRunDidNotCoverWhollyIsNullInJsonAndADashInTheTable) {
  // A 12 s run: 9-20 is reached only to 12 s, 20-30 not at all; neither has figures.
  const std::vector<TimeWindow> windows = {{"0-9", 0, 9}, {"9-20", 9, 20}, {"20-30", 20, 30}};
  const RunSummary s = Summarize(Synthetic(Decaying, [](double) { return 0.0; }), kUMax, windows);
  const nlohmann::ordered_json json = ToJson("paper", {s});
  const nlohmann::ordered_json& run = json["runs"][0];
  EXPECT_GT(run["windows"]["0-9"]["mpa"].get<double>(), 0.0);
  EXPECT_TRUE(run["windows"]["9-20"].is_null()) << json.dump();
  EXPECT_TRUE(run["windows"]["20-30"].is_null()) << json.dump();
  // What the run and each window covered.
  EXPECT_EQ(run["span_s"], nlohmann::ordered_json::array({0.0, 12.0}));
  EXPECT_EQ(run["covered_s"]["0-9"], nlohmann::ordered_json::array({0.0, 9.0}));
  EXPECT_EQ(run["covered_s"]["9-20"], nlohmann::ordered_json::array({9.0, 12.0}));
  EXPECT_TRUE(run["covered_s"]["20-30"].is_null());

  const std::string table = FormatSummaryTable({s});
  for (const char* window : {"9-20", "20-30"}) {
    const std::string line = TableLine(table, window);
    ASSERT_FALSE(line.empty()) << table;
    EXPECT_EQ(line.find("e-"), std::string::npos) << line;  // no figure, zeros or otherwise
    EXPECT_EQ(line.find("e+"), std::string::npos) << line;
    EXPECT_NE(line.find(" - "), std::string::npos) << line;
  }
  EXPECT_NE(TableLine(table, "9-20").find(" 9-12 "), std::string::npos) << table;
  EXPECT_NE(TableLine(table, "20-30").find(" none "), std::string::npos) << table;
  EXPECT_NE(TableLine(table, "0-9").find("e-"), std::string::npos) << table;
}

// A 12 s run whose reference steps at every whole second: moving (dy_r = 0.05 m/s) for the first
// 0.1 s of each second, still for the other 0.9 s: twelve holds of 0.9 s.
RunTrace Steps(const std::function<double(double)>& error, const std::function<double(double)>& u) {
  RunTrace trace = Synthetic(error, u);
  for (TraceSample& s : trace.samples) {
    s.controller.reference.dy = std::fmod(s.sensor.t + 1e-9, 1.0) < 0.1 ? 0.05 : 0.0;
  }
  return trace;
}

TEST(Stability, ALoopRingingAtTheEndOfAMidRunHoldIsNotStableAndTheHoldIsNamed) {
  // 10.7 Hz, 1.6 mm and 1.5 V over the end of the hold 2.1-3 s only; the last hold is quiet.
  const auto ringing = [](double t) {
    return t >= 2.4 && t < 3 ? std::sin(2 * kPi * 10.7 * t) : 0;
  };
  const RunSummary s = Summarize(Steps([&](double t) { return 1.6e-3 * ringing(t); },
                                       [&](double t) { return 0.75 * ringing(t); }),
                                 kUMax, PaperWindows());
  EXPECT_EQ(s.stable, false);
  EXPECT_EQ(s.stability.reason,
            "the hold at t = 2.1-3 s (y_r 1 mm) did not settle: e swings 3.2 mm > 1 mm over its "
            "last 0.5 s");
  ASSERT_EQ(s.stability.holds.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(s.stability.holds[i].settled, i != 2) << i;
  const HoldJudgement& h = s.stability.holds[2];
  EXPECT_DOUBLE_EQ(h.judged.begin_s, 2.5);
  EXPECT_DOUBLE_EQ(h.judged.end_s, 3.0);
  EXPECT_NEAR(h.u_swing, 1.5, 0.01);
  // The JSON lists each hold judged with its figures.
  const nlohmann::ordered_json json = ToJson("steps", {s})["runs"][0];
  EXPECT_EQ(json["stable"], false);
  EXPECT_EQ(json["stability"]["holds"].size(), 12u);
  EXPECT_EQ(json["stability"]["holds"][2]["hold_s"], nlohmann::ordered_json::array({2.1, 3.0}));
  EXPECT_EQ(json["stability"]["holds"][2]["settled"], false);
  // Ringing in u alone, within the error bound: the sustained-oscillation check.
  const RunSummary swinging =
      Summarize(Steps([](double) { return 0.0; }, [&](double t) { return 0.75 * ringing(t); }),
                kUMax, PaperWindows());
  EXPECT_EQ(swinging.stable, false);
  EXPECT_NE(swinging.stability.reason.find("u swings 1.5 V > 1 V"), std::string::npos)
      << swinging.stability.reason;
}

TEST(Stability, AnOffsetHeldStillIsSettledAndReportedAsItsError) {
  // The load stuck on friction 1.5 mm short of every hold's reference, creeping 0.05 mm in the
  // judged half second: a settled loop, not an unstable one; its error is what the hold reports.
  const RunSummary s = Summarize(Steps([](double t) { return 1.5e-3 - 1e-4 * std::fmod(t, 1.0); },
                                       [](double) { return 0.26; }),
                                 kUMax, PaperWindows());
  EXPECT_EQ(s.stable, true) << s.stability.reason;
  ASSERT_EQ(s.stability.holds.size(), 12u);
  for (const HoldJudgement& h : s.stability.holds) {
    EXPECT_NEAR(h.max_error, 1.45e-3, 1e-6);
    EXPECT_NEAR(h.error_swing, 0.05e-3, 1e-6);
  }
  // The same offset moving by more than the bound is not settled.
  const RunSummary drifting = Summarize(
      Steps([](double t) { return 4e-3 * std::fmod(t, 1.0); }, [](double) { return 0.26; }), kUMax,
      PaperWindows());
  EXPECT_EQ(drifting.stable, false);
  EXPECT_NE(drifting.stability.reason.find("e swings 1.98 mm > 1 mm"), std::string::npos)
      << drifting.stability.reason;
}

// The bound itself, from both sides: an error creeping over the judged half second (0.5-0.995 s
// of each hold, 0.495 s of samples) by 0.98 mm is settled, by 1.02 mm it is not. A bound moved
// anywhere between the 0.05 and 1.98 mm above would pass that test but fail this one.
TEST(Stability, TheErrorSwingBoundIsOneMillimetreFromBothSides) {
  for (const double swing : {0.98e-3, 1.02e-3}) {
    const double rate = swing / 0.495;  // m per s of the hold
    const RunSummary s = Summarize(
        Steps([&](double t) { return rate * std::fmod(t, 1.0); }, [](double) { return 0.26; }),
        kUMax, PaperWindows());
    ASSERT_EQ(s.stability.holds.size(), 12u);
    EXPECT_NEAR(s.stability.holds[5].error_swing, swing, 1e-9);
    EXPECT_EQ(s.stable, swing < 1e-3) << "swing " << swing << ": " << s.stability.reason;
  }
}

TEST(Stability, ARunWithoutAHoldLongEnoughIsNotJudgedNeverUnstable) {
  RunTrace moving = Synthetic(Decaying, [](double) { return 0.0; });
  for (TraceSample& s : moving.samples) s.controller.reference.dy = 0.1;  // a sine, say
  const RunSummary s = Summarize(moving, kUMax, PaperWindows());
  EXPECT_FALSE(s.stable.has_value());
  EXPECT_EQ(s.stability.reason,
            "not judged: the reference holds for no stretch of 0.8 s (0.3 s to settle, the last "
            "0.5 s judged) in the run's t = 0-12 s");
  EXPECT_TRUE(ToJson("paper", {s})["runs"][0]["stable"].is_null());
  const std::string line = TableLine(FormatSummaryTable({s}), "0-9");
  EXPECT_EQ(line.substr(line.size() - 2), " -") << line;
  // Not finite is unstable however short the run.
  moving.samples[5].sensor.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Summarize(moving, kUMax, PaperWindows()).stable, false);
}

TEST(Stability, TheLongestSaturatedStretchIsReported) {
  // Saturated over samples 100-139 (0.2 s) and 500-509 (0.05 s): 50 of 2400.
  const auto bursts = [](double t) {
    const long k = std::lround(t / kPeriod);
    return (k >= 100 && k < 140) || (k >= 500 && k < 510) ? kUMax : 0.0;
  };
  const RunSummary s = Summarize(Synthetic(Decaying, bursts), kUMax, PaperWindows());
  EXPECT_DOUBLE_EQ(s.saturated_share, 50.0 / 2400);
  EXPECT_DOUBLE_EQ(s.longest_saturation_s, 0.2);
  EXPECT_EQ(s.stable, true);  // saturated only before the judged end of the one hold
}

}  // namespace
}  // namespace nhms
