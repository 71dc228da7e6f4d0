// Live traffic the real programs must survive, over udpm on loopback: messages on the project
// channels they read whose string length cannot be one (INT32_MIN made lcm-gen 1.3.1's decode read
// ~2 GB past the packet and crash the receiver; see undecodable_message_test.cc). nhms-sim counts
// them on the command channel and never applies them; nhms-ctrl ignores them on the sim-status
// channel; both keep the loop at its rate and stop cleanly.
//
// Commands that are not finite, out of range, cut, padded, of another type or noise, and a flood
// at 20 times the rate: tests/apps/lcm_realtime_test.cc
// RealtimeLoopTest.BadCommandsAndAFloodNeverReachTheValve (lockstep over memq:
// tests/apps/nodes_test.cc LoopOverMemq.LockstepNeverAppliesARefusedCommand).

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>

#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

#include "support/background_program.h"
#include "support/loopback_route.h"

namespace nhms {
namespace {

using namespace std::chrono_literals;
using test::BackgroundProgram;
using test::BinPath;
using test::ProgramResult;

constexpr char kProbe[] = "robustness-probe";

// `message` encoded with the length field of its string kProbe replaced by `length`.
template <class Msg>
std::vector<std::uint8_t> WithStringLength(const Msg& message, std::int32_t length) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  bytes.resize(
      static_cast<std::size_t>(message.encode(bytes.data(), 0, static_cast<int>(bytes.size()))));
  const std::size_t at = std::string(bytes.begin(), bytes.end()).find(kProbe);
  EXPECT_NE(at, std::string::npos);
  const auto u = static_cast<std::uint32_t>(length);
  for (int i = 0; i < 4; ++i) bytes[at - 4 + i] = static_cast<std::uint8_t>(u >> (24 - 8 * i));
  return bytes;
}

TEST(LiveTraffic, ImpossibleStringLengthsAreCountedAndSurvived) {
  ASSERT_TRUE(test::MulticastRoutedThroughLoopback());
  const std::string url = test::UdpmUrl(7680);
  LcmTransport transport(url);
  transport.SetDropFilter({});
  const ChannelNames channels;
  Subscription<sim_status_t> status(transport, channels.sim_status);
  BackgroundProgram sim(BinPath("nhms-sim"), {"--mode", "realtime", "--lcm-url", url});
  BackgroundProgram ctrl(BinPath("nhms-ctrl"), {"--controller", "pi", "--lcm-url", url});
  ASSERT_TRUE(transport.HandleUntil(
      [&] { return status.has_message() && !status.latest().watchdog_active; }, 10s))
      << "the controller never took over";
  const sim_status_t before = status.latest();

  command_t command{};
  command.seq = before.steps;
  command.u = 9.5;  // in range: were it decoded, the valve could take it
  command.controller = kProbe;
  sim_status_t fake_status{};
  fake_status.mode = kProbe;
  fake_status.finished = 1;  // were it decoded, the controller would stop
  const std::int32_t lengths[] = {std::numeric_limits<std::int32_t>::min(),
                                  std::numeric_limits<std::int32_t>::min() + 1, -1, 0};
  for (const std::int32_t length : lengths) {
    const std::vector<std::uint8_t> bad_command = WithStringLength(command, length);
    transport.PublishBytes(channels.command, bad_command.data(),
                           static_cast<int>(bad_command.size()));
    const std::vector<std::uint8_t> bad_status = WithStringLength(fake_status, length);
    transport.PublishBytes(channels.sim_status, bad_status.data(),
                           static_cast<int>(bad_status.size()));
  }

  // 400 ms later: every bad command counted, none applied, and the loop still closed.
  const auto end = std::chrono::steady_clock::now() + 400ms;
  transport.HandleUntil([&] { return std::chrono::steady_clock::now() >= end; }, 1s);
  ASSERT_FALSE(sim.Exited()) << sim.Wait().err;
  ASSERT_FALSE(ctrl.Exited()) << ctrl.Wait().err;
  const sim_status_t after = status.latest();
  EXPECT_EQ(after.commands_undecodable - before.commands_undecodable,
            static_cast<std::int64_t>(std::size(lengths)));
  const std::int64_t periods = after.steps - before.steps;
  EXPECT_GE(periods, 60);  // 400 ms at 200 Hz, less the status period
  // A dead controller answers nothing; a busy machine may make a live one miss a period or two.
  EXPECT_GE(after.commands_applied - before.commands_applied, periods * 8 / 10)
      << "the controller kept answering";
  EXPECT_FALSE(after.watchdog_active);
  EXPECT_LT(std::abs(after.u_applied), 9.5) << "pi on the paper scenario never asks for 9.5 V";

  sim.Signal(SIGTERM);
  ctrl.Signal(SIGTERM);
  const ProgramResult sim_end = sim.Wait(5s), ctrl_end = ctrl.Wait(5s);
  EXPECT_TRUE(sim_end.status.ok()) << sim_end.err;
  EXPECT_TRUE(ctrl_end.status.ok()) << ctrl_end.err;
}

}  // namespace
}  // namespace nhms
