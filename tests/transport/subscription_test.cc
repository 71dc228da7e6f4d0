// Publish/subscribe over LCM's in-process memq:// provider: latest value, counts, drain, bytes
// that do not decode, handlers, raw subscriptions and lifetimes.
#include "nhms/transport/subscription.h"

#include <chrono>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/time.h>

#include "nhms/core/errors.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/raw_subscription.h"

#include "support/encode.h"

namespace nhms {
namespace {

using std::chrono::milliseconds;

sensor_t Sensor(std::int64_t seq) {
  SensorSample sample;
  sample.t = 0.005 * static_cast<double>(seq);
  sample.y = 1e-3 * static_cast<double>(seq);
  return ToSensorMessage(sample, seq);
}

using test::Encode;

class MemqTest : public ::testing::Test {
 protected:
  MemqTest() { transport.SetDropFilter({}); }  // whatever the environment says
  LcmTransport transport{"memq://"};
};

TEST_F(MemqTest, KeepsTheLatestMessageAndCounts) {
  Subscription<sensor_t> sensor(transport, "NHMS_SENSOR");
  EXPECT_FALSE(sensor.has_message());
  EXPECT_FALSE(sensor.TakeNew().has_value());

  transport.Publish("NHMS_SENSOR", Sensor(1));
  EXPECT_EQ(transport.Drain(), 1);
  ASSERT_TRUE(sensor.has_message());
  EXPECT_EQ(sensor.latest().seq, 1);
  EXPECT_EQ(sensor.received_count(), 1);
  EXPECT_GT(sensor.latest_receive_utime(), 0);

  EXPECT_TRUE(sensor.has_new());
  const auto taken = sensor.TakeNew();
  ASSERT_TRUE(taken.has_value());
  EXPECT_EQ(taken->seq, 1);
  EXPECT_FALSE(sensor.has_new());
  EXPECT_FALSE(sensor.TakeNew().has_value());
  EXPECT_EQ(sensor.latest().seq, 1);  // taking does not forget the latest

  transport.Publish("NHMS_SENSOR", Sensor(2));
  transport.Drain();
  EXPECT_EQ(sensor.TakeNew()->seq, 2);
  EXPECT_EQ(sensor.received_count(), 2);
  EXPECT_EQ(transport.stats().published, 2);
  EXPECT_EQ(transport.stats().handled, 2);
}

TEST_F(MemqTest, DrainHandlesEverythingQueuedAndEndsOnTheNewest) {
  Subscription<sensor_t> sensor(transport, "NHMS_SENSOR");
  for (int seq = 1; seq <= 3; ++seq) transport.Publish("NHMS_SENSOR", Sensor(seq));
  EXPECT_EQ(transport.Drain(), 3);
  EXPECT_EQ(sensor.latest().seq, 3);
  EXPECT_EQ(sensor.received_count(), 3);
  EXPECT_EQ(transport.Drain(), 0);
}

TEST_F(MemqTest, CountsBytesThatDoNotDecodeAndKeepsTheLatestGoodMessage) {
  Subscription<sensor_t> sensor(transport, "NHMS_SENSOR");
  Subscription<command_t> command(transport, "NHMS_COMMAND");
  transport.Publish("NHMS_SENSOR", Sensor(7));
  transport.Drain();
  ASSERT_EQ(sensor.TakeNew()->seq, 7);

  std::vector<std::uint8_t> truncated = Encode(Sensor(8));
  truncated.pop_back();
  transport.PublishBytes("NHMS_SENSOR", truncated.data(), static_cast<int>(truncated.size()));

  std::vector<std::uint8_t> trailing = Encode(Sensor(9));
  trailing.push_back(0);
  transport.PublishBytes("NHMS_SENSOR", trailing.data(), static_cast<int>(trailing.size()));

  command_t wrong_type{};
  wrong_type.seq = 10;
  transport.Publish("NHMS_SENSOR", wrong_type);

  transport.PublishBytes("NHMS_SENSOR", "hi", 2);
  EXPECT_EQ(transport.Drain(), 4);

  EXPECT_EQ(sensor.undecodable_count(), 4);
  EXPECT_EQ(sensor.received_count(), 1);
  EXPECT_FALSE(sensor.has_new());
  EXPECT_EQ(sensor.latest().seq, 7);
  EXPECT_EQ(command.received_count(), 0);  // the command went to the sensor channel
}

TEST_F(MemqTest, CountsAStringWithACorruptLengthAsUndecodable) {
  Subscription<command_t> command(transport, "NHMS_COMMAND");
  command_t message{};
  message.controller = "pi";
  std::vector<std::uint8_t> bytes = Encode(message);
  // The string's int32 length sits after hash, utime, seq, u and p_l_desired (5 x 8 bytes).
  const std::uint8_t minus_five[4] = {0xff, 0xff, 0xff, 0xfb};
  std::memcpy(bytes.data() + 40, minus_five, 4);
  transport.PublishBytes("NHMS_COMMAND", bytes.data(), static_cast<int>(bytes.size()));
  transport.Drain();
  EXPECT_EQ(command.undecodable_count(), 1);
  EXPECT_FALSE(command.has_message());
}

TEST_F(MemqTest, HandlerSeesEveryMessageInOrder) {
  std::vector<std::int64_t> seen;
  Subscription<sensor_t> sensor(transport, "NHMS_SENSOR",
                                [&](const sensor_t& m) { seen.push_back(m.seq); });
  for (int seq = 1; seq <= 3; ++seq) transport.Publish("NHMS_SENSOR", Sensor(seq));
  transport.HandleFor(milliseconds(100));
  EXPECT_EQ(seen, (std::vector<std::int64_t>{1, 2, 3}));
}

TEST_F(MemqTest, HandlerExceptionIsRethrownAfterLcmReturns) {
  int calls = 0;
  Subscription<sensor_t> sensor(transport, "NHMS_SENSOR", [&](const sensor_t& m) {
    ++calls;
    if (m.seq == 2) throw InputError("bad sensor 2");
  });
  for (int seq = 1; seq <= 3; ++seq) transport.Publish("NHMS_SENSOR", Sensor(seq));
  EXPECT_THROW(transport.Drain(), InputError);
  EXPECT_EQ(calls, 3);  // the queue was still drained
  EXPECT_EQ(sensor.latest().seq, 3);
  transport.Publish("NHMS_SENSOR", Sensor(4));
  EXPECT_EQ(transport.Drain(), 1);  // and the transport carries on
}

TEST_F(MemqTest, EveryMatchingSubscriptionGetsTheMessage) {
  Subscription<sensor_t> first(transport, "NHMS_SENSOR");
  Subscription<sensor_t> second(transport, "NHMS_SENSOR");
  transport.Publish("NHMS_SENSOR", Sensor(5));
  transport.Drain();
  EXPECT_EQ(first.latest().seq, 5);
  EXPECT_EQ(second.latest().seq, 5);
}

TEST_F(MemqTest, ChannelNamesAreExactNotRegexes) {
  Subscription<sensor_t> dotted(transport, "A.B");
  transport.Publish("AXB", Sensor(1));
  transport.Publish("A.B", Sensor(2));
  transport.Drain();
  EXPECT_EQ(dotted.received_count(), 1);
  EXPECT_EQ(dotted.latest().seq, 2);
}

TEST_F(MemqTest, HandleForWaitsAtMostTheTimeout) {
  Subscription<sensor_t> sensor(transport, "NHMS_SENSOR");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(transport.HandleFor(milliseconds(30)), 0);
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, milliseconds(25));
  EXPECT_LT(waited, milliseconds(1000));
}

// A signal whose handler returns (here SIGALRM every 2 ms, as libFuzzer's and profilers'
// timers send) cuts LCM's select short with EINTR: HandleFor waits on, neither throwing nor
// returning early, and still takes a message.
TEST_F(MemqTest, HandleForWaitsOnThroughSignals) {
  struct sigaction on_alarm {};
  on_alarm.sa_handler = [](int) {};  // no SA_RESTART: select returns EINTR
  struct sigaction before {};
  ASSERT_EQ(sigaction(SIGALRM, &on_alarm, &before), 0);
  itimerval every_2_ms{{0, 2000}, {0, 2000}};
  ASSERT_EQ(setitimer(ITIMER_REAL, &every_2_ms, nullptr), 0);
  Subscription<sensor_t> sensor(transport, "NHMS_SENSOR");
  const auto start = std::chrono::steady_clock::now();
  int handled = -1;
  EXPECT_NO_THROW(handled = transport.HandleFor(milliseconds(50)));
  const auto waited = std::chrono::steady_clock::now() - start;
  transport.Publish("NHMS_SENSOR", Sensor(4));
  int handled_after = -1;
  EXPECT_NO_THROW(handled_after = transport.HandleFor(milliseconds(50)));
  itimerval off{};
  setitimer(ITIMER_REAL, &off, nullptr);
  sigaction(SIGALRM, &before, nullptr);
  EXPECT_EQ(handled, 0);
  EXPECT_GE(waited, milliseconds(45)) << "returned early on a signal";
  EXPECT_EQ(handled_after, 1);
  EXPECT_EQ(sensor.latest().seq, 4);
}

TEST_F(MemqTest, HandleUntilStopsWhenDoneOrAtTheTimeout) {
  Subscription<sensor_t> sensor(transport, "NHMS_SENSOR");
  EXPECT_FALSE(transport.HandleUntil([&] { return sensor.has_message(); }, milliseconds(20)));
  transport.Publish("NHMS_SENSOR", Sensor(3));
  EXPECT_TRUE(transport.HandleUntil([&] { return sensor.has_message(); }, milliseconds(1000)));
  EXPECT_EQ(sensor.latest().seq, 3);
}

TEST_F(MemqTest, RawSubscriptionSeesEveryMatchingChannelWithSizeAndType) {
  struct Seen {
    std::string channel;
    int size;
    std::string type;
    std::int64_t receive_utime;
  };
  std::vector<Seen> seen;
  RawSubscription monitor(transport, "NHMS_.*", [&](const RawMessage& m) {
    seen.push_back(
        {m.channel, m.size, std::string(IdentifyMessageType(m.data, m.size)), m.receive_utime});
  });
  const sensor_t sensor = Sensor(1);
  transport.Publish("NHMS_SENSOR", sensor);
  transport.Publish("NHMS_COMMAND", ToCommandMessage({}, sensor, "pi"));
  transport.Publish("OTHER_SENSOR", sensor);
  transport.PublishBytes("NHMS_NOISE", "xyz", 3);
  transport.Drain();

  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(monitor.received_count(), 3);
  EXPECT_EQ(seen[0].channel, "NHMS_SENSOR");
  EXPECT_EQ(seen[0].size, sensor.getEncodedSize());
  EXPECT_EQ(seen[0].type, "nhms.sensor_t");
  EXPECT_GT(seen[0].receive_utime, 0);
  EXPECT_EQ(seen[1].channel, "NHMS_COMMAND");
  EXPECT_EQ(seen[1].type, "nhms.command_t");
  EXPECT_EQ(seen[2].channel, "NHMS_NOISE");
  EXPECT_EQ(seen[2].size, 3);
  EXPECT_EQ(seen[2].type, "");
}

TEST_F(MemqTest, UnsubscribesWhenDestroyed) {
  auto sensor = std::make_unique<Subscription<sensor_t>>(transport, "NHMS_SENSOR");
  sensor.reset();
  transport.Publish("NHMS_SENSOR", Sensor(1));
  EXPECT_EQ(transport.Drain(), 0);  // nobody listens any more
}

TEST(LcmTransportTest, SubscriptionThatOutlivesItsTransportGoesQuiet) {
  auto transport = std::make_unique<LcmTransport>("memq://");
  Subscription<sensor_t> sensor(*transport, "NHMS_SENSOR");
  RawSubscription monitor(*transport, ".*", {});
  transport.reset();  // then the subscriptions' destructors must not touch it
  EXPECT_FALSE(sensor.has_message());
}

TEST(LcmTransportTest, DropFilterHoldsBackMessagesOnItsChannels) {
  LcmTransport transport("memq://");
  transport.SetDropFilter({1.0, 1, {"NHMS_COMMAND"}});
  Subscription<sensor_t> sensor(transport, "NHMS_SENSOR");
  Subscription<command_t> command(transport, "NHMS_COMMAND");
  for (int seq = 1; seq <= 5; ++seq) {
    transport.Publish("NHMS_SENSOR", Sensor(seq));
    transport.Publish("NHMS_COMMAND", ToCommandMessage({}, Sensor(seq), "pi"));
  }
  transport.Drain();
  EXPECT_EQ(sensor.received_count(), 5);
  EXPECT_EQ(command.received_count(), 0);
  EXPECT_EQ(transport.stats().dropped, 5);
  EXPECT_EQ(transport.stats().published, 5);
}

TEST(LcmTransportTest, RefusesUrlsThatCouldLeaveThisMachineBeforeOpeningLcm) {
  EXPECT_THROW(LcmTransport("udpm://239.255.76.67:7611?ttl=1"), InputError);
  EXPECT_THROW(LcmTransport("udpm://192.168.1.10:7611?ttl=0"), InputError);
  EXPECT_THROW(LcmTransport("tcpq://example.com:7700"), InputError);
}

TEST(LcmTransportTest, RefusesAFileUrlLcmCannotOpen) {
  try {
    LcmTransport transport("file:///nonexistent/dir/log.lcm?mode=r");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("file:///nonexistent/dir/log.lcm"), std::string::npos);
  }
}

}  // namespace
}  // namespace nhms
