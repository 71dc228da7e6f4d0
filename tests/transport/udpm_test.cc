// LCM over UDP multicast on this machine only: the route check agrees with `ip route get`, and a
// message makes the round trip between two LCM instances on this test's own port.
#include <chrono>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/multicast_route.h"
#include "nhms/transport/subscription.h"

#include "support/loopback_route.h"

namespace nhms {
namespace {

const std::string kUrl = test::UdpmUrl(7611);  // this test's own port

class UdpmTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(test::MulticastRoutedThroughLoopback());
    route_ = test::IpRouteGet();
  }
  std::string route_;
};

TEST_F(UdpmTest, NetlinkRouteAgreesWithIpRouteGet) {
  const MulticastRoute route = QueryMulticastRoute(test::kMulticastGroup);
  EXPECT_EQ(route.device, "lo");
  EXPECT_TRUE(route.multicast);
  EXPECT_NE(route_.find("dev " + route.device + " "), std::string::npos) << route_;
}

TEST_F(UdpmTest, SensorAndCommandMakeTheRoundTrip) {
  LcmTransport sim(kUrl);
  LcmTransport ctrl(kUrl);
  sim.SetDropFilter({});
  ctrl.SetDropFilter({});
  EXPECT_EQ(sim.url().port, 7611);

  Subscription<sensor_t> sensor(ctrl, "NHMS_SENSOR");
  Subscription<command_t> command(sim, "NHMS_COMMAND");

  SensorSample sample;
  sample.t = 0.1 + 0.2;
  sample.y = 1.0 / 3.0;
  sample.p_a = 4.2e6;
  const sensor_t sent = ToSensorMessage(sample, 60);
  sim.Publish("NHMS_SENSOR", sent);
  ASSERT_TRUE(ctrl.HandleUntil([&] { return sensor.has_message(); }, std::chrono::seconds(2)))
      << "no sensor message over " << kUrl;
  EXPECT_EQ(sensor.latest().seq, 60);
  EXPECT_EQ(sensor.latest().t, sample.t);
  EXPECT_EQ(sensor.latest().y, sample.y);
  EXPECT_EQ(sensor.latest().p_a, sample.p_a);

  ControlOutput output;
  output.u = -1.25;
  ctrl.Publish("NHMS_COMMAND", ToCommandMessage(output, sensor.latest(), "pi"));
  ASSERT_TRUE(sim.HandleUntil([&] { return command.has_message(); }, std::chrono::seconds(2)))
      << "no command message over " << kUrl;
  EXPECT_EQ(command.latest().seq, 60);
  EXPECT_EQ(command.latest().utime, sent.utime);
  EXPECT_EQ(command.latest().u, -1.25);
  EXPECT_EQ(command.undecodable_count(), 0);
}

// LCM 1.3.1's udpm reader thread drops the newest message of a subscription whose queue holds
// 30; the transport lifts that bound so a drain ends on the newest message.
TEST_F(UdpmTest, DrainAfterABacklogEndsOnTheNewestMessage) {
  LcmTransport sim(kUrl);
  LcmTransport ctrl(kUrl);
  sim.SetDropFilter({});
  Subscription<sensor_t> sensor(ctrl, "NHMS_SENSOR");
  constexpr int kBacklog = 100;
  for (int seq = 1; seq <= kBacklog; ++seq) {
    SensorSample sample;
    sample.t = 0.005 * seq;
    sim.Publish("NHMS_SENSOR", ToSensorMessage(sample, seq));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // all queued, none handled
  ctrl.HandleUntil([&] { return sensor.received_count() >= kBacklog; }, std::chrono::seconds(2));
  EXPECT_EQ(sensor.received_count(), kBacklog);
  EXPECT_EQ(sensor.latest().seq, kBacklog);
}

}  // namespace
}  // namespace nhms
