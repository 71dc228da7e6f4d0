// The kernel channel filter on udpm (src/transport/channel_filter.h): a transport receives
// exactly the channels it subscribes to, whatever their names' lengths, and a listener with a
// regex subscription on the same group still receives everything the others filter away.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/raw_subscription.h"
#include "nhms/transport/subscription.h"

#include "support/loopback_route.h"

namespace nhms {
namespace {

const std::string kUrl = test::UdpmUrl(7614);  // this test's own port

TEST(ChannelFilterTest, DeliversTheSubscribedChannelsOnlyAndEveryListenerKeepsTheRest) {
  ASSERT_TRUE(test::MulticastRoutedThroughLoopback());
  LcmTransport sender(kUrl);
  LcmTransport filtered(kUrl);
  LcmTransport everything(kUrl);
  // Names of every length modulo 4, one the prefix of another: each word of the comparison.
  const std::vector<std::string> wanted{"AB", "ABC", "ABCDEFG", "NHMS_RUN123_SENSOR"};
  const std::vector<std::string> unwanted{"A", "ABCD", "ABCDEF", "NHMS_RUN123_SENSORX", "X"};
  // Typed subscriptions, so the filter is on (a regex one passes everything); one byte does not
  // decode, so each message arriving is counted as undecodable.
  std::vector<std::unique_ptr<Subscription<sensor_t>>> subscriptions;
  for (const std::string& channel : wanted) {
    subscriptions.push_back(std::make_unique<Subscription<sensor_t>>(filtered, channel));
  }
  const auto heard = [&] {
    std::vector<std::int64_t> counts;
    for (const auto& s : subscriptions) counts.push_back(s->undecodable_count());
    return counts;
  };
  const std::vector<std::int64_t> once(wanted.size(), 1);
  std::int64_t heard_by_all = 0;
  RawSubscription all(everything, ".*", [&](const RawMessage&) { ++heard_by_all; });

  const std::uint8_t one_byte = 7;  // the shortest packet a subscribed channel can have
  for (const std::string& channel : unwanted) sender.PublishBytes(channel, &one_byte, 1);
  for (const std::string& channel : wanted) sender.PublishBytes(channel, &one_byte, 1);
  const auto total = static_cast<std::int64_t>(wanted.size() + unwanted.size());
  ASSERT_TRUE(
      everything.HandleUntil([&] { return heard_by_all == total; }, std::chrono::seconds(2)))
      << heard_by_all << " of " << total;
  ASSERT_TRUE(filtered.HandleUntil([&] { return heard() == once; }, std::chrono::seconds(2)));
  // What the kernel let through beyond the subscriptions reached LCM, which drops it: the
  // transport's count of handled messages says so.
  filtered.HandleFor(std::chrono::milliseconds(50));
  EXPECT_EQ(heard(), once);
  EXPECT_EQ(filtered.stats().handled, static_cast<std::int64_t>(wanted.size()));
}

}  // namespace
}  // namespace nhms
