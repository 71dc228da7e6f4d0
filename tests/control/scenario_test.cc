#include "nhms/control/scenario.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "nhms/control/csv_scenario.h"
#include "nhms/core/errors.h"

#include "support/temp_dir.h"

namespace nhms {
namespace {

constexpr double kMm = 1e-3;

TEST(PaperScenario, FollowsTheTableOfControlMd) {
  const auto s = MakeScenario("paper", {});
  EXPECT_EQ(s->name(), "paper");
  EXPECT_DOUBLE_EQ(s->duration(), 12.0);
  EXPECT_NEAR(s->RawReference(0.0), 4.5 * kMm, 1e-15);
  EXPECT_NEAR(s->RawReference(0.05), 10.0 * kMm, 1e-12);  // sin(pi/2): 4.5 + 5.5 mm
  EXPECT_NEAR(s->RawReference(0.15), -1.0 * kMm, 1e-12);  // sin(3 pi/2): 4.5 - 5.5 mm
  EXPECT_NEAR(s->RawReference(2.999),
              4.5 * kMm + 5.5 * kMm * std::sin(2 * 3.14159265358979323846 * 5 * 2.999), 1e-15);
  const double steps[] = {10, -1, 10, -1, 10, -1};
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(s->RawReference(3.0 + i), steps[i] * kMm) << "t = " << 3 + i;
    EXPECT_DOUBLE_EQ(s->RawReference(3.5 + i), steps[i] * kMm) << "t = " << 3.5 + i;
    EXPECT_DOUBLE_EQ(s->RawReference(3.995 + i), steps[i] * kMm) << "t = " << 3.995 + i;
  }
  EXPECT_EQ(s->RawReference(9.0), 0.0);
  EXPECT_EQ(s->RawReference(9.995), 0.0);
  EXPECT_DOUBLE_EQ(s->RawReference(10.0), 1.0 * kMm);
  EXPECT_DOUBLE_EQ(s->RawReference(10.995), 1.0 * kMm);
  EXPECT_EQ(s->RawReference(11.0), 0.0);
  EXPECT_EQ(s->RawReference(12.0), 0.0);
}

TEST(SetpointScenario, HoldsTheLastTargetWithinTheStrokeAndCountsTheRest) {
  ScenarioLimits limits;
  limits.setpoint_limit_m = 0.048;
  auto s = MakeScenario("setpoint", limits);
  EXPECT_EQ(s->name(), "setpoint");
  EXPECT_EQ(s->duration(), 0.0);
  EXPECT_EQ(s->RawReference(3.0), 0.0);
  auto& setpoint = dynamic_cast<SetpointScenario&>(*s);
  EXPECT_TRUE(setpoint.Offer(0.004));
  EXPECT_EQ(s->RawReference(100.0), 0.004);
  EXPECT_TRUE(setpoint.Offer(-0.048));  // the limit itself is inside
  EXPECT_TRUE(setpoint.Offer(0.004));
  for (const double refused : {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity(), 0.080, -0.0481, 1e297}) {
    EXPECT_EQ(setpoint.Refusal(refused),
              std::isfinite(refused) ? "beyond the stroke less its margin" : "not finite")
        << refused;
    EXPECT_FALSE(setpoint.Offer(refused)) << refused;
  }
  EXPECT_EQ(setpoint.Refusal(0.048), "");
  EXPECT_EQ(setpoint.limit(), 0.048);
  EXPECT_EQ(setpoint.refused(), 5);
  EXPECT_EQ(s->RawReference(100.0), 0.004);
}

TEST(PaperScenario, HasTheSeedsWindows) {
  const auto w = MakeScenario("paper", {})->own_windows();
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].label, "0-9");
  EXPECT_EQ(w[1].label, "9-11");
}

TEST(MakeScenario, UnknownNameIsNamedWithTheValidOnes) {
  try {
    MakeScenario("papr", {});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'papr'"), std::string::npos) << what;
    EXPECT_NE(what.find("paper"), std::string::npos) << what;
    EXPECT_NE(what.find("setpoint"), std::string::npos) << what;
    EXPECT_NE(what.find("FILE.csv"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

// t,r,interp: linear rows are straight lines to the next row's r, hold rows hold, the last
// row's interp is never used; t,r keeps holding every row.
TEST(CsvScenario, LinearRowsRampToTheNextRowAndHoldRowsHold) {
  const test::TempDir dir;
  const CsvScenario ramp(dir.Write("ramp.csv",
                                   "t,r,interp\n0,0,linear\n2,0.02,hold\n"
                                   "3,0.01,linear\n4,-0.01,hold\n5,0,hold\n"),
                         0.005, 0.048);
  EXPECT_EQ(ramp.duration(), 5.0);
  EXPECT_EQ(ramp.RawReference(0), 0.0);
  EXPECT_DOUBLE_EQ(ramp.RawReference(0.5), 0.005);
  EXPECT_DOUBLE_EQ(ramp.RawReference(1.0), 0.01);
  EXPECT_DOUBLE_EQ(ramp.RawReference(1.999), 0.01999);
  EXPECT_EQ(ramp.RawReference(2.0), 0.02);  // the row itself, exactly
  EXPECT_EQ(ramp.RawReference(2.7), 0.02);  // hold
  EXPECT_EQ(ramp.RawReference(3.0), 0.01);
  EXPECT_DOUBLE_EQ(ramp.RawReference(3.25), 0.005);
  EXPECT_DOUBLE_EQ(ramp.RawReference(3.75), -0.005);
  EXPECT_EQ(ramp.RawReference(4.5), -0.01);
  EXPECT_EQ(ramp.RawReference(5.0), 0.0);
  EXPECT_EQ(ramp.RawReference(-1.0), 0.0);

  const CsvScenario steps(dir.Write("steps.csv", "t,r\n0,0\n2,0.02\n3,0\n"), 0.005, 0.048);
  EXPECT_EQ(steps.RawReference(1.0), 0.0);
  EXPECT_EQ(steps.RawReference(2.5), 0.02);
}

TEST(CsvScenario, InterpIsHoldOrLinearOnEveryRow) {
  const test::TempDir dir;
  const std::pair<std::string, std::string> bad[] = {
      {"t,r,interp\n0,0,cubic\n1,0,hold\n", ":2: interp must be hold or linear, got 'cubic'"},
      {"t,r,interp\n0,0\n1,0,hold\n", ":2: expected 't,r,interp'"},
      {"t,r,interp\n0,0,linear\n1,0,\n", ":3: interp must be hold or linear, got ''"},
      {"t,r,interp\n0,0,linear,x\n1,0,hold\n", ":2: expected 't,r,interp'"},
      {"t,r,Interp\n0,0,linear\n1,0,hold\n",
       ":1: the header must be exactly 't,r' (s, m) or "
       "'t,r,interp'"},
  };
  int i = 0;
  for (const auto& [text, says] : bad) {
    const std::string path = dir.Write("bad" + std::to_string(i++) + ".csv", text);
    try {
      CsvScenario(path, 0.005, 0.048);
      ADD_FAILURE() << text << ": not refused";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path + says), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace nhms
