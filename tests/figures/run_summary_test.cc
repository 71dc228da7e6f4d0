// Summarize on synthetic traces: `stable` as docs/control.md "Stability, as judged" defines it, and
// windows without samples shown as missing, never as zeros.

#include "nhms/figures/run_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "nhms/figures/run_report.h"

namespace nhms {
namespace {

constexpr double kPeriod = 0.005;
constexpr double kUMax = 10.0;
constexpr double kPi = 3.14159265358979323846;

// A 12 s run at 200 Hz whose error, voltage and desired pressure at t are given.
RunTrace Synthetic(const std::function<double(double)>& error, const std::function<double(double)>& u,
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
  EXPECT_TRUE(s.stable);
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
  EXPECT_FALSE(s.stable);
}

TEST(Stability, TheErrorInTheTailMustStayWithinAMillimetre) {
  const auto offset = [](double) { return 1.5e-3; };
  EXPECT_FALSE(Summarize(Synthetic(offset, [](double) { return 1.0; }), kUMax, PaperWindows()).stable);
}

TEST(Stability, OneSaturatedSampleInTheTailMakesItUnstable) {
  // t = 11.8 s is sample 2360, in the last 0.5 s.
  const auto spike = [](double t) { return std::round(t / kPeriod) == 2360 ? kUMax : 0.0; };
  const RunSummary s = Summarize(Synthetic(Decaying, spike), kUMax, PaperWindows());
  EXPECT_FALSE(s.stable);
  EXPECT_DOUBLE_EQ(s.saturated_share, 1.0 / 2400);
  // The same spike before the tail (a large step may saturate for a while): stable.
  const auto early = [](double t) { return std::round(t / kPeriod) == 2000 ? kUMax : 0.0; };
  EXPECT_TRUE(Summarize(Synthetic(Decaying, early), kUMax, PaperWindows()).stable);
}

TEST(Stability, ANonFiniteStateAnywhereMakesItUnstable) {
  const auto nan_once = [](double t) {
    return std::round(t / kPeriod) == 100 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  };
  EXPECT_FALSE(Summarize(Synthetic(Decaying, nan_once), kUMax, PaperWindows()).stable);
}

TEST(Stability, AnIdealInnerLoopIsJudgedOnTheDesiredPressure) {
  // u reaches no valve there: a saturated u says nothing, a swinging p_Ld does.
  const auto saturated = [](double) { return kUMax; };
  const auto steady = [](double t) { return 1e6 + 1e4 * std::exp(-t); };
  const auto swinging = [](double t) { return 1e6 + 2e5 * std::sin(2 * kPi * 10 * t); };
  EXPECT_TRUE(Summarize(Synthetic(Decaying, saturated, steady, true), kUMax, PaperWindows()).stable);
  EXPECT_FALSE(
      Summarize(Synthetic(Decaying, saturated, swinging, true), kUMax, PaperWindows()).stable);
}

TEST(Windows, AWindowWithoutSamplesIsNullInJsonAndADashInTheTable) {
  const std::vector<TimeWindow> windows = {{"0-9", 0, 9}, {"20-30", 20, 30}};
  const RunSummary s =
      Summarize(Synthetic(Decaying, [](double) { return 0.0; }), kUMax, windows);
  const nlohmann::ordered_json json = ToJson("paper", {s});
  EXPECT_TRUE(json["runs"][0]["windows"]["20-30"].is_null()) << json.dump();
  EXPECT_GT(json["runs"][0]["windows"]["0-9"]["mpa"].get<double>(), 0.0);
  const std::string table = FormatSummaryTable({s});
  const std::size_t row = table.find("20-30");
  ASSERT_NE(row, std::string::npos) << table;
  const std::string line = table.substr(row, table.find('\n', row) - row);
  EXPECT_EQ(line.find("0.000e+00"), std::string::npos) << line;
  EXPECT_NE(line.find(" - "), std::string::npos) << line;
}

}  // namespace
}  // namespace nhms
