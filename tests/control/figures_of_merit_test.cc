#include "nhms/control/figures_of_merit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

TEST(FiguresOfMerit, PaperWindowsAreTheSeedsTable2) {
  const auto w = PaperWindows();
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].label, "0-9");
  EXPECT_EQ(w[0].begin_s, 0.0);
  EXPECT_EQ(w[0].end_s, 9.0);
  EXPECT_EQ(w[1].label, "9-11");
  EXPECT_EQ(w[1].begin_s, 9.0);
  EXPECT_EQ(w[1].end_s, 11.0);
}

TEST(FiguresOfMerit, KnownSequence) {
  FiguresOfMerit fom({{"a", 0.0, 1.0}, {"b", 1.0, 2.0}});
  // Window a: e = +3, -1, +2, -4 -> MPA 2.5, APA |0| = 0, RMS sqrt(30/4), max 4.
  fom.Add(0.0, 3.0);
  fom.Add(0.25, -1.0);
  fom.Add(0.5, 2.0);
  fom.Add(0.75, -4.0);
  // Window b ([1, 2): t = 1 belongs here, t = 2 to neither): e = 1, 1, -2 -> MPA 4/3,
  // APA 0, RMS sqrt(2), max 2.
  fom.Add(1.0, 1.0);
  fom.Add(1.5, 1.0);
  fom.Add(1.999, -2.0);
  fom.Add(2.0, 100.0);
  fom.Add(-0.1, 100.0);
  const auto r = fom.Result(TimeSpan{0, 2});
  ASSERT_EQ(r.size(), 2u);
  const WindowMetrics& a = r[0].second;
  EXPECT_EQ(a.samples, 4);
  EXPECT_DOUBLE_EQ(a.mpa, 2.5);
  EXPECT_DOUBLE_EQ(a.apa, 0.0);
  EXPECT_DOUBLE_EQ(a.rms, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(a.max, 4.0);
  const WindowMetrics& b = r[1].second;
  EXPECT_EQ(b.samples, 3);
  EXPECT_DOUBLE_EQ(b.mpa, 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(b.apa, 0.0);
  EXPECT_DOUBLE_EQ(b.rms, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(b.max, 2.0);
  EXPECT_EQ(r[1].first.label, "b");
}

TEST(FiguresOfMerit, ApaIsTheMagnitudeOfTheMeanAndNeverAboveMpa) {
  FiguresOfMerit fom({{"w", 0.0, 10.0}});
  for (int k = 0; k < 10; ++k) fom.Add(k, -0.001 * (k % 3 + 1));  // all negative
  const WindowMetrics m = fom.Result(TimeSpan{0, 10})[0].second;
  EXPECT_GT(m.apa, 0.0);
  EXPECT_DOUBLE_EQ(m.apa, m.mpa);  // one sign: |mean e| = mean |e|
  FiguresOfMerit mixed({{"w", 0.0, 10.0}});
  for (int k = 0; k < 10; ++k) mixed.Add(k, (k % 2 ? 1 : -1) * 0.001 * (k + 1));
  const WindowMetrics n = mixed.Result(TimeSpan{0, 10})[0].second;
  EXPECT_NEAR(n.apa, 0.0005, 1e-15);  // mean of -1, 2, -3, ..., 10 (mm) = 0.5 mm
  EXPECT_NEAR(n.mpa, 0.0055, 1e-15);
  EXPECT_LT(n.apa, n.mpa);
}

TEST(FiguresOfMerit, AWindowTheRunDidNotCoverWhollyIsNotComputed) {
  // A run over [0, 10): 0-9 covered, 9-11 reached only to 10, 12-13 not reached.
  FiguresOfMerit fom({{"0-9", 0, 9}, {"9-11", 9, 11}, {"12-13", 12, 13}});
  for (int k = 0; k < 1000; ++k) fom.Add(0.01 * k, 0.001);
  const auto r = fom.Result(TimeSpan{0, 10});
  ASSERT_EQ(r.size(), 3u);
  EXPECT_TRUE(r[0].second.computed);
  EXPECT_DOUBLE_EQ(r[0].second.mpa, 0.001);
  EXPECT_FALSE(r[1].second.computed);
  EXPECT_TRUE(std::isnan(r[1].second.mpa));  // never zeros
  EXPECT_EQ(r[1].second.samples, 100);
  ASSERT_TRUE(r[1].second.covered.has_value());
  EXPECT_EQ(SpanLabel(*r[1].second.covered), "9-10");
  EXPECT_FALSE(r[2].second.computed);
  EXPECT_FALSE(r[2].second.covered.has_value());
  // A run without a span (it faulted) computes none.
  EXPECT_FALSE(fom.Result(std::nullopt)[0].second.computed);
}

TEST(FiguresOfMerit, DefaultWindowsAreTheScenariosTheRunCoversElseTheWholeRun) {
  const auto labels = [](const std::vector<TimeWindow>& windows) {
    std::string out;
    for (const TimeWindow& w : windows) out += (out.empty() ? "" : ",") + w.label;
    return out;
  };
  EXPECT_EQ(labels(DefaultWindows(PaperWindows(), {0, 12})), "0-9,9-11");
  EXPECT_EQ(labels(DefaultWindows(PaperWindows(), {0, 10})), "0-9");
  EXPECT_EQ(labels(DefaultWindows(PaperWindows(), {0, 6})), "0-6");  // nhms-sweep --duration 6
  EXPECT_EQ(labels(DefaultWindows(PaperWindows(), {0, 1})), "0-1");  // nhms-run --duration 1
  EXPECT_EQ(labels(DefaultWindows(PaperWindows(), {36.5, 40.5})), "36.5-40.5");  // a rig's log
  EXPECT_EQ(labels(DefaultWindows({}, {0, 10})), "0-10");
  // To the microsecond: a run ending 1e-9 s short of 11 s covers 9-11.
  EXPECT_EQ(labels(DefaultWindows(PaperWindows(), {0, 11 - 1e-9})), "0-9,9-11");
}

TEST(FiguresOfMerit, AWindowBeyondAKnownRunIsRefusedNamingTheRun) {
  EXPECT_NO_THROW(
      RequireWithinRun(ParseTimeWindows("0-9,9-12", "--windows"), {0, 12}, "--windows"));
  try {
    RequireWithinRun(ParseTimeWindows("0-9,0-20", "--windows"), {0, 12}, "--windows");
    ADD_FAILURE() << "0-20 on a 12 s run accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--windows: window '0-20' reaches beyond the run, which covers 0-12 s");
  }
}

}  // namespace
}  // namespace nhms
