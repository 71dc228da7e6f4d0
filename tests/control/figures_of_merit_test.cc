#include "nhms/control/figures_of_merit.h"

#include <gtest/gtest.h>

#include <cmath>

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
  const auto r = fom.Result();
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
  const WindowMetrics m = fom.Result()[0].second;
  EXPECT_GT(m.apa, 0.0);
  EXPECT_DOUBLE_EQ(m.apa, m.mpa);  // one sign: |mean e| = mean |e|
  FiguresOfMerit mixed({{"w", 0.0, 10.0}});
  for (int k = 0; k < 10; ++k) mixed.Add(k, (k % 2 ? 1 : -1) * 0.001 * (k + 1));
  const WindowMetrics n = mixed.Result()[0].second;
  EXPECT_NEAR(n.apa, 0.0005, 1e-15);  // mean of -1, 2, -3, ..., 10 (mm) = 0.5 mm
  EXPECT_NEAR(n.mpa, 0.0055, 1e-15);
  EXPECT_LT(n.apa, n.mpa);
}

TEST(FiguresOfMerit, EmptyWindowIsAllZero) {
  FiguresOfMerit fom(PaperWindows());
  fom.Add(9.5, 0.01);
  const auto r = fom.Result();
  EXPECT_EQ(r[0].second.samples, 0);
  EXPECT_EQ(r[0].second.mpa, 0.0);
  EXPECT_EQ(r[1].second.samples, 1);
  EXPECT_DOUBLE_EQ(r[1].second.max, 0.01);
}

}  // namespace
}  // namespace nhms
