#include "nhms/control/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nhms/core/errors.h"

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
  EXPECT_NEAR(s->RawReference(2.999), 4.5 * kMm + 5.5 * kMm * std::sin(2 * 3.14159265358979323846 * 5 * 2.999),
              1e-15);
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
    EXPECT_FALSE(setpoint.Offer(refused)) << refused;
  }
  EXPECT_EQ(setpoint.refused(), 5);
  EXPECT_EQ(s->RawReference(100.0), 0.004);
}

TEST(PaperScenario, HasTheSeedsWindows) {
  const auto w = MakeScenario("paper", {})->windows(12.0);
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

}  // namespace
}  // namespace nhms
