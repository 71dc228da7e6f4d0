// nhms-spy's numbers: rate and jitter of arrivals over the sliding window, types by fingerprint,
// and every kind of bad message counted, never fatal.
#include "nhms/monitor/channel_statistics.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/transport/messages.h"

#include "support/encode.h"

namespace nhms {
namespace {

using test::Encode;

constexpr std::int64_t kStart = 1'700'000'000'000'000;  // us, a wall-clock time

void AddSensor(ChannelStatistics& stats, std::int64_t t, std::int64_t seq) {
  const auto bytes = Encode(ToSensorMessage(SensorSample{}, seq));
  stats.Add("NHMS_SENSOR", bytes.data(), static_cast<int>(bytes.size()), t);
}

const ChannelSnapshot& Find(const std::vector<ChannelSnapshot>& channels, const std::string& name) {
  for (const ChannelSnapshot& c : channels) {
    if (c.channel == name) return c;
  }
  ADD_FAILURE() << name << " not in the snapshot";
  static const ChannelSnapshot none;
  return none;
}

TEST(ChannelStatisticsTest, RegularArrivalsGiveTheirRateAndNoJitter) {
  ChannelStatistics stats(1.0);
  for (int k = 0; k <= 400; ++k) AddSensor(stats, kStart + 5000 * k, k);  // 200 Hz for 2 s
  const auto channels = stats.Snapshot(kStart + 5000 * 400);
  ASSERT_EQ(channels.size(), 1u);
  const ChannelSnapshot& s = channels[0];
  EXPECT_EQ(s.type, "nhms.sensor_t");
  EXPECT_EQ(s.count, 401);
  EXPECT_EQ(s.undecodable, 0);
  EXPECT_DOUBLE_EQ(s.period_ms, 5.0);
  EXPECT_DOUBLE_EQ(s.rate_hz, 200.0);
  EXPECT_DOUBLE_EQ(s.jitter_ms, 0.0);
}

TEST(ChannelStatisticsTest, JitterIsTheStandardDeviationOfThePeriodInTheWindow) {
  ChannelStatistics stats(1.0);
  // Periods alternate 4 ms and 6 ms; only the last second's arrivals count.
  std::int64_t t = kStart;
  for (int k = 0; k < 1000; ++k) {
    t += (k % 2 == 0) ? 4000 : 6000;
    AddSensor(stats, t, k);
  }
  const ChannelSnapshot s = stats.Snapshot(t)[0];
  // 200 periods end in (t - 1 s, t], of mean 5 ms and deviations of 1 ms.
  EXPECT_NEAR(s.period_ms, 5.0, 0.01);
  EXPECT_NEAR(s.rate_hz, 200.0, 0.5);
  const double n = 200;
  EXPECT_NEAR(s.jitter_ms, std::sqrt(n / (n - 1)), 0.01);
}

TEST(ChannelStatisticsTest, AChannelSlowerThanTheWindowShowsItsRate) {
  ChannelStatistics stats(1.0);
  for (int k = 0; k < 5; ++k) AddSensor(stats, kStart + 1'000'000 * k, k);  // 1 Hz
  const ChannelSnapshot s = stats.Snapshot(kStart + 4'000'000 + 300'000)[0];
  EXPECT_DOUBLE_EQ(s.rate_hz, 1.0);
  EXPECT_DOUBLE_EQ(s.period_ms, 1000.0);
  EXPECT_EQ(s.jitter_ms, 0.0);
}

TEST(ChannelStatisticsTest, AChannelThatFallsSilentDropsToZeroRateButKeepsItsCount) {
  ChannelStatistics stats(1.0);
  for (int k = 0; k < 50; ++k) AddSensor(stats, kStart + 20000 * k, k);  // 50 Hz
  EXPECT_NEAR(stats.Snapshot(kStart + 20000 * 49)[0].rate_hz, 50.0, 1e-9);
  const ChannelSnapshot later = stats.Snapshot(kStart + 20000 * 49 + 1500000)[0];
  EXPECT_EQ(later.count, 50);
  EXPECT_EQ(later.rate_hz, 0.0);
  EXPECT_EQ(later.jitter_ms, 0.0);
}

TEST(ChannelStatisticsTest, BadMessagesAreCountedAndShownNeverFatal) {
  ChannelStatistics stats(1.0);
  const auto sensor = Encode(ToSensorMessage(SensorSample{}, 3));
  const auto command = Encode(ToCommandMessage({}, ToSensorMessage(SensorSample{}, 3), "pi"));
  const std::vector<std::uint8_t> garbage = {'n', 'o', 't', ' ', 'l', 'c', 'm', '!', '!', '!'};
  std::int64_t t = kStart;
  stats.Add("NHMS_SENSOR", sensor.data(), static_cast<int>(sensor.size()), t += 5000);
  stats.Add("NHMS_SENSOR", sensor.data(), static_cast<int>(sensor.size()) - 3, t += 5000);  // cut
  stats.Add("NHMS_SENSOR", command.data(), static_cast<int>(command.size()), t += 5000);    // type
  stats.Add("NHMS_SENSOR", garbage.data(), static_cast<int>(garbage.size()), t += 5000);
  stats.Add("NHMS_SENSOR", garbage.data(), 0, t += 5000);  // empty
  stats.Add("OTHER", garbage.data(), static_cast<int>(garbage.size()), t);
  stats.Add("OTHER_COMMAND", command.data(), static_cast<int>(command.size()), t);
  const auto channels = stats.Snapshot(t);
  ASSERT_EQ(channels.size(), 3u);
  const ChannelSnapshot& s = Find(channels, "NHMS_SENSOR");
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(s.undecodable, 4);
  EXPECT_EQ(s.type, "?");  // the newest one
  EXPECT_EQ(Find(channels, "OTHER").type, "?");
  EXPECT_EQ(Find(channels, "OTHER").undecodable, 1);
  // Not a project channel: any nhms type is fine there.
  EXPECT_EQ(Find(channels, "OTHER_COMMAND").type, "nhms.command_t");
  EXPECT_EQ(Find(channels, "OTHER_COMMAND").undecodable, 0);
}

TEST(ChannelStatisticsTest, AnotherPrefixMakesItsOwnChannelsTheProjectChannels) {
  ChannelStatistics stats(1.0, ChannelNames("RIG2_"));
  const auto command = Encode(command_t{});
  stats.Add("RIG2_SENSOR", command.data(), static_cast<int>(command.size()), kStart);
  stats.Add("NHMS_SENSOR", command.data(), static_cast<int>(command.size()), kStart);
  const auto channels = stats.Snapshot(kStart);
  EXPECT_EQ(Find(channels, "RIG2_SENSOR").undecodable, 1);
  EXPECT_EQ(Find(channels, "NHMS_SENSOR").undecodable, 0);
}

TEST(ChannelStatisticsTest, RefusesAWindowThatIsNotPositive) {
  EXPECT_THROW(ChannelStatistics(0.0), InputError);
  EXPECT_THROW(ChannelStatistics(-1.0), InputError);
  EXPECT_THROW(ChannelStatistics(NAN), InputError);
}

}  // namespace
}  // namespace nhms
