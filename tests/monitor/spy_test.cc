// nhms-spy, the real program over udpm on this test's own port: the snapshot of --duration lists
// every channel with the rate it is published at, counts bad messages, and shows the fields of
// the channel asked for. The publisher is this test, at rates it knows.
#include <atomic>
#include <chrono>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>

#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"

#include "spy_output.h"
#include "support/background_program.h"
#include "support/loopback_route.h"
#include "support/one_line_error.h"

namespace nhms {
namespace {

using test::BackgroundProgram;
using test::BinPath;
using test::ParseSpyTable;
using test::ProgramResult;
using test::SpyRow;

constexpr char kUrl[] = "udpm://239.255.76.67:7660?ttl=0";  // this test's own port

class SpyTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(test::MulticastRoutedThroughLoopback()); }
};

// Publishes the six channels at their own rates, paced on absolute deadlines, until stopped.
void PublishSixChannels(const std::atomic<bool>& stop, std::atomic<long>& sensors_sent) {
  LcmTransport transport(kUrl);
  transport.SetDropFilter({});
  const ChannelNames channels;
  const std::vector<std::uint8_t> junk = {'j', 'u', 'n', 'k'};
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; !stop; ++k) {  // 200 Hz
    SensorSample sample;
    sample.t = 0.005 * k;
    sample.y = 1e-3;
    const sensor_t sensor = ToSensorMessage(sample, k);
    transport.Publish(channels.sensor, sensor);
    transport.Publish(channels.plant_state, plant_state_t{});
    transport.Publish(channels.command, ToCommandMessage({1.5, 0}, sensor, "casc-lugre"));
    transport.Publish(channels.controller_state, controller_state_t{});
    if (k % 10 == 0) transport.Publish(channels.sim_status, sim_status_t{});  // 20 Hz
    if (k % 40 == 0) transport.Publish(channels.setpoint, setpoint_t{});      // 5 Hz
    if (k < 3) transport.PublishBytes(channels.command, junk.data(), 4);      // never decodes
    ++sensors_sent;
    std::this_thread::sleep_until(start + std::chrono::microseconds(5000 * (k + 1)));
  }
}

TEST_F(SpyTest, TheSnapshotListsEveryChannelWithItsRateTypeAndBadMessages) {
  std::atomic<bool> stop{false};
  std::atomic<long> sensors_sent{0};
  BackgroundProgram spy(BinPath("nhms-spy"),
                        {"--lcm-url", kUrl, "--duration", "2.5", "--channel", "NHMS_COMMAND"});
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the spy subscribes
  std::thread publisher(PublishSixChannels, std::cref(stop), std::ref(sensors_sent));
  const ProgramResult spied = spy.Wait(std::chrono::seconds(10));
  stop = true;
  publisher.join();
  ASSERT_EQ(spied.exit_code(), 0) << spied.err;
  const std::string& out = spied.out;
  const std::map<std::string, SpyRow> rows = ParseSpyTable(out);

  const std::map<std::string, std::pair<std::string, double>> expected = {
      {"NHMS_SENSOR", {"nhms.sensor_t", 200}},
      {"NHMS_PLANT_STATE", {"nhms.plant_state_t", 200}},
      {"NHMS_COMMAND", {"nhms.command_t", 200}},
      {"NHMS_CONTROLLER_STATE", {"nhms.controller_state_t", 200}},
      {"NHMS_SIM_STATUS", {"nhms.sim_status_t", 20}},
      {"NHMS_SETPOINT", {"nhms.setpoint_t", 5}}};
  EXPECT_EQ(rows.size(), expected.size()) << out;
  for (const auto& [channel, type_rate] : expected) {
    ASSERT_EQ(rows.count(channel), 1u) << channel << " missing:\n" << out;
    const SpyRow& row = rows.at(channel);
    EXPECT_EQ(row.type, type_rate.first) << out;
    EXPECT_NEAR(row.rate_hz, type_rate.second, 0.05 * type_rate.second) << channel << "\n" << out;
    EXPECT_NEAR(row.period_ms, 1e3 / type_rate.second, 0.05 * 1e3 / type_rate.second) << out;
    // Jitter's value depends on the machine's load (its arithmetic is unit-tested exactly).
    EXPECT_GE(row.jitter_ms, 0.0);
    EXPECT_GT(row.count, 0);
  }
  // All sent in the 2.2 s the spy listened, give or take the start-up.
  EXPECT_GT(rows.at("NHMS_SENSOR").count, 380) << out;
  EXPECT_LE(rows.at("NHMS_SENSOR").count, sensors_sent.load());
  EXPECT_EQ(rows.at("NHMS_COMMAND").undecodable, 3) << out;
  EXPECT_EQ(rows.at("NHMS_SENSOR").undecodable, 0) << out;
  // The fields of the channel asked for, the newest command.
  EXPECT_NE(out.find("NHMS_COMMAND (nhms.command_t), latest message:"), std::string::npos) << out;
  EXPECT_NE(out.find("  controller          \"casc-lugre\""), std::string::npos) << out;
  EXPECT_NE(out.find("  u                   1.5"), std::string::npos) << out;
}

TEST_F(SpyTest, APrefixKeepsToOneExperimentsChannels) {
  std::atomic<bool> stop{false};
  std::atomic<long> sent{0};
  BackgroundProgram spy(BinPath("nhms-spy"),
                        {"--lcm-url", kUrl, "--duration", "1", "--channel-prefix", "RIG2_"});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::thread publisher(PublishSixChannels, std::cref(stop), std::ref(sent));
  const ProgramResult spied = spy.Wait(std::chrono::seconds(10));
  stop = true;
  publisher.join();
  ASSERT_EQ(spied.exit_code(), 0) << spied.err;
  EXPECT_TRUE(ParseSpyTable(spied.out).empty()) << spied.out;
  EXPECT_NE(spied.out.find("(no messages yet)"), std::string::npos) << spied.out;
}

TEST_F(SpyTest, CtrlCEndsTheListeningWithTheSnapshotSoFar) {
  BackgroundProgram spy(BinPath("nhms-spy"), {"--lcm-url", kUrl, "--duration", "30"});
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto sent = std::chrono::steady_clock::now();
  spy.Signal(SIGINT);
  const ProgramResult spied = spy.Wait(std::chrono::seconds(5));
  EXPECT_EQ(spied.exit_code(), 0) << spied.err;
  EXPECT_LT(std::chrono::steady_clock::now() - sent, std::chrono::seconds(1));
  EXPECT_EQ(spied.err, "");
  EXPECT_NE(spied.out.find("nhms-spy  " + std::string(kUrl)), std::string::npos) << spied.out;
}

TEST_F(SpyTest, BadFlagsExitWith2AndOneLine) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--duration", "-1"},
                                               {"--window", "0", "--duration", "1"},
                                               {"--channel-prefix", "NO SPACES"},
                                               {"--lcm-url", "udpm://239.255.76.67:7660?ttl=1"}}) {
    SCOPED_TRACE(args[0]);
    const ProgramResult r = test::RunToEnd(BinPath("nhms-spy"), args, {}, std::chrono::seconds(10));
    test::ExpectOneLineError(r, "nhms-spy", 2, {});
  }
}

}  // namespace
}  // namespace nhms
