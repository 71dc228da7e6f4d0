// The packet-loss test hook: a seeded, deterministic share of publishes is dropped.
#include "nhms/transport/drop_filter.h"

#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

std::vector<bool> Decisions(DropFilter& filter, const std::string& channel, int n) {
  std::vector<bool> drops;
  for (int i = 0; i < n; ++i) drops.push_back(filter.ShouldDrop(channel));
  return drops;
}

int Count(const std::vector<bool>& drops) {
  int count = 0;
  for (bool drop : drops) count += drop ? 1 : 0;
  return count;
}

TEST(DropFilterTest, DropsAboutTheRequestedShare) {
  DropFilter filter({0.2, 42, {}});
  const int dropped = Count(Decisions(filter, "NHMS_SENSOR", 10000));
  // Binomial(10000, 0.2): mean 2000, sd 40; 4 sd either side.
  EXPECT_GT(dropped, 1840);
  EXPECT_LT(dropped, 2160);
}

TEST(DropFilterTest, SameSeedSameDropsOtherSeedOtherDrops) {
  DropFilter a({0.3, 7, {}}), b({0.3, 7, {}}), c({0.3, 8, {}});
  const auto drops_a = Decisions(a, "X", 1000);
  EXPECT_EQ(drops_a, Decisions(b, "X", 1000));
  EXPECT_NE(drops_a, Decisions(c, "X", 1000));
}

TEST(DropFilterTest, FiltersOnlyItsChannelsAndDrawsOnlyForThem) {
  DropFilter alone({0.5, 3, {"NHMS_SENSOR"}});
  DropFilter interleaved({0.5, 3, {"NHMS_SENSOR"}});
  std::vector<bool> sensor_drops;
  for (int i = 0; i < 200; ++i) {
    EXPECT_FALSE(interleaved.ShouldDrop("NHMS_PLANT_STATE"));
    sensor_drops.push_back(interleaved.ShouldDrop("NHMS_SENSOR"));
  }
  EXPECT_EQ(sensor_drops, Decisions(alone, "NHMS_SENSOR", 200));
  EXPECT_GT(Count(sensor_drops), 0);
}

TEST(DropFilterTest, RateZeroNeverAndRateOneAlways) {
  DropFilter never({0.0, 1, {}}), always({1.0, 1, {}});
  EXPECT_FALSE(never.enabled());
  EXPECT_EQ(Count(Decisions(never, "X", 100)), 0);
  EXPECT_EQ(Count(Decisions(always, "X", 100)), 100);
}

TEST(DropFilterTest, RefusesARateOutsideZeroToOne) {
  EXPECT_THROW(DropFilter({1.5, 1, {}}), InputError);
  EXPECT_THROW(DropFilter({-0.1, 1, {}}), InputError);
}

class DropFilterEnvironmentTest : public ::testing::Test {
 protected:
  void TearDown() override {
    unsetenv("NHMS_TEST_DROP_RATE");
    unsetenv("NHMS_TEST_DROP_SEED");
    unsetenv("NHMS_TEST_DROP_CHANNELS");
  }
};

TEST_F(DropFilterEnvironmentTest, ReadsRateSeedAndChannels) {
  setenv("NHMS_TEST_DROP_RATE", "0.25", 1);
  setenv("NHMS_TEST_DROP_SEED", "12345", 1);
  setenv("NHMS_TEST_DROP_CHANNELS", "NHMS_SENSOR,NHMS_COMMAND", 1);
  const DropFilterConfig config = DropFilterConfig::FromEnvironment();
  EXPECT_EQ(config.rate, 0.25);
  EXPECT_EQ(config.seed, 12345u);
  EXPECT_EQ(config.channels, (std::vector<std::string>{"NHMS_SENSOR", "NHMS_COMMAND"}));
}

TEST_F(DropFilterEnvironmentTest, UnsetMeansOff) {
  unsetenv("NHMS_TEST_DROP_RATE");
  const DropFilterConfig config = DropFilterConfig::FromEnvironment();
  EXPECT_EQ(config.rate, 0.0);
  EXPECT_TRUE(config.channels.empty());
  EXPECT_FALSE(DropFilter(config).enabled());
}

TEST_F(DropFilterEnvironmentTest, MalformedValuesNameTheVariable) {
  for (const char* bad : {"abc", "0.1x", "1.5", "nan"}) {
    setenv("NHMS_TEST_DROP_RATE", bad, 1);
    try {
      DropFilterConfig::FromEnvironment();
      ADD_FAILURE() << "accepted NHMS_TEST_DROP_RATE=" << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("NHMS_TEST_DROP_RATE"), std::string::npos) << e.what();
    }
  }
  setenv("NHMS_TEST_DROP_RATE", "0.1", 1);
  for (const char* bad : {"-1", "x", "99999999999999999999999"}) {
    setenv("NHMS_TEST_DROP_SEED", bad, 1);
    EXPECT_THROW(DropFilterConfig::FromEnvironment(), InputError) << bad;
  }
}

}  // namespace
}  // namespace nhms
