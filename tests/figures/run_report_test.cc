// The summary table that nhms-run and nhms-report print: APA only where it is a bias to speak of.
#include "nhms/figures/run_report.h"

#include <string>

#include <gtest/gtest.h>

namespace nhms {
namespace {

RunSummary OneWindow(double apa, double rms) {
  RunSummary run;
  run.controller = "casc-lugre";
  run.transport = "inproc";
  WindowMetrics m;
  m.computed = true;
  m.mpa = 0.8 * rms;
  m.apa = apa;
  m.rms = rms;
  m.max = 3 * rms;
  m.covered = TimeSpan{0, 9};
  run.windows.push_back({TimeWindow{"0-9", 0, 9}, m});
  run.stable = true;
  return run;
}

TEST(SummaryTable, AnApaOfATenthOfTheRmsOrMoreIsShown) {
  const std::string table = FormatSummaryTable({OneWindow(3.0e-5, 3.0e-4)});
  EXPECT_NE(table.find(" 3.000e-05 "), std::string::npos) << table;
  EXPECT_EQ(table.find("~0"), std::string::npos) << table;
}

TEST(SummaryTable, AnApaBelowATenthOfTheRmsIsNearZeroWithItsNote) {
  const std::string table = FormatSummaryTable({OneWindow(2.9e-5, 3.0e-4)});
  EXPECT_EQ(table.find("2.900e-05"), std::string::npos) << table;
  EXPECT_NE(table.find("        ~0 "), std::string::npos) << table;
  EXPECT_NE(table.find("APA ~0: the mean error is below a tenth of its RMS"), std::string::npos)
      << table;
  // RMS and max stay.
  EXPECT_NE(table.find(" 3.000e-04 "), std::string::npos) << table;
  EXPECT_NE(table.find(" 9.000e-04 "), std::string::npos) << table;
}

TEST(SummaryTable, AWindowNotCoveredHasNoFiguresAndNoNote) {
  RunSummary run = OneWindow(1e-9, 3.0e-4);
  run.windows[0].second.computed = false;
  const std::string table = FormatSummaryTable({run});
  EXPECT_EQ(table.find("~0"), std::string::npos) << table;
  EXPECT_EQ(table.find("e-"), std::string::npos) << table;
}

}  // namespace
}  // namespace nhms
