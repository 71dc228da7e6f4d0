// Isolation (docs/interfaces.md) with the real programs over udpm: a rig holding a setpoint on the
// default channels is left alone by nhms-run beside it, two nhms-run at once on one URL both give
// the in-process figures, and on a live pair's channels a second controller, sim or nhms-run is
// refused (exit 2, naming the other party) while foreign commands are counted, named and never
// applied.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/session_id.h"
#include "nhms/transport/subscription.h"

#include "run_figures.h"
#include "support/background_program.h"
#include "support/loopback_route.h"
#include "support/rig_key.h"
#include "support/rig_priority.h"

namespace nhms {
namespace {

using test::AtRigPriority;
using test::BackgroundProgram;
using test::BinPath;
using test::CountLines;
using test::Describe;
using test::ProgramResult;
using test::RunJson;
using test::RunToEnd;
using test::UdpmUrl;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// A rig's traffic on the default channels, as a monitor beside it sees it.
class RigMonitor {
 public:
  explicit RigMonitor(const std::string& url)
      : transport_(url),
        sensors_(transport_, channels_.sensor),
        plant_(transport_, channels_.plant_state),
        status_(transport_, channels_.sim_status, [this](const sim_status_t& s) {
          u_applied_max_ = std::max(u_applied_max_, std::fabs(s.u_applied));
        }) {
    transport_.SetDropFilter({});
    test::SignAsTheRig(transport_);  // what it sends is a party's of the rig, never a forger's
  }
  bool Until(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    return transport_.HandleUntil(done, timeout);
  }
  void For(std::chrono::milliseconds time) {
    const auto end = Clock::now() + time;
    Until([&] { return Clock::now() >= end; }, time + 10ms);
  }
  bool Paired() const { return status_.has_message() && !status_.latest().watchdog_active; }

  LcmTransport& transport() { return transport_; }
  const ChannelNames& channels() const { return channels_; }
  const Subscription<sensor_t>& sensors() const { return sensors_; }
  const Subscription<plant_state_t>& plant() const { return plant_; }
  const Subscription<sim_status_t>& status() const { return status_; }
  double u_applied_max() const { return u_applied_max_; }  // |V| over every status

 private:
  LcmTransport transport_;
  ChannelNames channels_;
  Subscription<sensor_t> sensors_;
  Subscription<plant_state_t> plant_;
  Subscription<sim_status_t> status_;
  double u_applied_max_ = 0;
};

class IsolationTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(test::MulticastRoutedThroughLoopback()); }
};

TEST_F(IsolationTest, ARigHoldingASetpointIsLeftAloneByARunBesideIt) {
  const std::string url = UdpmUrl(7781);
  constexpr double kSetpoint = 5e-3;  // m
  RigMonitor rig(url);
  BackgroundProgram sim(BinPath("nhms-sim"),
                        AtRigPriority({"--mode", "realtime", "--lcm-url", url}));
  BackgroundProgram ctrl(
      BinPath("nhms-ctrl"),
      AtRigPriority({"--controller", "casc-lugre", "--scenario", "setpoint", "--lcm-url", url}));
  ASSERT_TRUE(rig.Until([&] { return rig.Paired(); }, 10s)) << "the rig's pair never formed";
  ASSERT_TRUE(RunToEnd(BinPath("nhms-setpoint"), {"5", "--lcm-url", url}).status.ok());
  // Settled: 100 plant states in a row within 0.05 mm.
  int settled = 0;
  const Subscription<plant_state_t> settle(
      rig.transport(), rig.channels().plant_state, [&](const plant_state_t& p) {
        settled = std::fabs(p.y - kSetpoint) < 0.05e-3 ? settled + 1 : 0;
      });
  ASSERT_TRUE(rig.Until([&] { return settled >= 100; }, 20s)) << rig.plant().latest().y;
  const sim_status_t before = rig.status().latest();

  double worst = 0;  // m, |y - setpoint| while the run goes
  std::int64_t plant_states = 0;
  const Subscription<plant_state_t> watch(rig.transport(), rig.channels().plant_state,
                                          [&](const plant_state_t& p) {
                                            worst = std::max(worst, std::fabs(p.y - kSetpoint));
                                            ++plant_states;
                                          });
  BackgroundProgram run(BinPath("nhms-run"), {"--transport", "lcm", "--controller", "pi",
                                              "--duration", "2", "--json", "--lcm-url", url});
  rig.Until([&] { return run.Exited(); }, 120s);
  rig.For(500ms);  // and a while after, as it left
  const ProgramResult r = run.Wait(1s);
  ASSERT_TRUE(r.status.ok()) << Describe(r);
  ASSERT_EQ(CountLines(r.out), 1) << r.out;

  EXPECT_LT(worst, 0.2e-3) << "the rig's load moved while the run went (watchdog trips "
                           << rig.status().latest().watchdog_trips - before.watchdog_trips << ")";
  EXPECT_GE(plant_states, 100) << "the rig kept publishing: at least the 0.5 s after the run";
  ASSERT_FALSE(sim.Exited()) << sim.Wait().err;
  ASSERT_FALSE(ctrl.Exited()) << ctrl.Wait().err;
  const sim_status_t& after = rig.status().latest();
  EXPECT_EQ(after.controller_session, before.controller_session) << "the same partner";
  EXPECT_EQ(after.commands_unpaired, 0);
  EXPECT_EQ(after.commands_for_other_sim, 0);
  EXPECT_EQ(after.sensors_other_sim, 0);

  test::ExpectSameFigures(
      nlohmann::json::parse(r.out),
      RunJson({"--transport", "inproc", "--controller", "pi", "--duration", "2", "--json"}), 1);
  sim.Signal(SIGTERM);
  EXPECT_TRUE(sim.Wait(5s).status.ok());
  EXPECT_TRUE(ctrl.Wait(5s).status.ok()) << "it left on its own sim's final status";
}

TEST_F(IsolationTest, TwoRunsAtOnceOnOneUrlBothGiveTheInProcessFigures) {
  const std::string url = UdpmUrl(7782);
  const std::vector<std::string> args = {
      "--transport", "lcm", "--controller", "pi", "--duration", "2", "--json", "--lcm-url", url};
  BackgroundProgram first(BinPath("nhms-run"), args);
  BackgroundProgram second(BinPath("nhms-run"), args);
  const ProgramResult a = first.Wait(120s), b = second.Wait(120s);
  ASSERT_TRUE(a.status.ok()) << Describe(a);
  ASSERT_TRUE(b.status.ok()) << Describe(b);
  const nlohmann::json inproc =
      RunJson({"--transport", "inproc", "--controller", "pi", "--duration", "2", "--json"});
  test::ExpectSameFigures(nlohmann::json::parse(a.out), inproc, 1);
  test::ExpectSameFigures(nlohmann::json::parse(b.out), inproc, 1);
}

TEST_F(IsolationTest, ASecondControllerSimOrRunIsRefusedAndForeignCommandsAreNeverApplied) {
  const std::string url = UdpmUrl(7783);
  RigMonitor rig(url);
  // A watchdog far above the default 50 ms: on a busy machine a stall of the controller must not
  // let the rogue below take over, as it rightly would after that long a silence.
  BackgroundProgram sim(BinPath("nhms-sim"),
                        {"--mode", "realtime", "--lcm-url", url, "--watchdog-ms", "1000"});
  BackgroundProgram ctrl(BinPath("nhms-ctrl"), {"--controller", "pi", "--lcm-url", url});
  ASSERT_TRUE(rig.Until([&] { return rig.Paired(); }, 10s)) << "the pair never formed";
  const std::string sim_party = "pid " + std::to_string(sim.pid()) + ", session";
  const std::string ctrl_party = "pid " + std::to_string(ctrl.pid()) + ", session";

  const ProgramResult second_ctrl =
      RunToEnd(BinPath("nhms-ctrl"), {"--controller", "casc", "--lcm-url", url}, {}, 10s);
  EXPECT_EQ(second_ctrl.exit_code(), 2) << Describe(second_ctrl);
  EXPECT_EQ(CountLines(second_ctrl.err), 1) << second_ctrl.err;
  EXPECT_EQ(second_ctrl.err.rfind("nhms-ctrl: NHMS_SENSOR: the sim there (" + sim_party, 0), 0u)
      << second_ctrl.err;
  EXPECT_NE(second_ctrl.err.find("obeys another controller (" + ctrl_party), std::string::npos)
      << second_ctrl.err;

  const ProgramResult second_sim =
      RunToEnd(BinPath("nhms-sim"), {"--mode", "realtime", "--lcm-url", url}, {}, 10s);
  EXPECT_EQ(second_sim.exit_code(), 2) << Describe(second_sim);
  EXPECT_EQ(CountLines(second_sim.err), 1) << second_sim.err;
  EXPECT_EQ(
      second_sim.err.rfind("nhms-sim: NHMS_SENSOR: another sim publishes there (" + sim_party, 0),
      0u)
      << second_sim.err;

  const ProgramResult run_on_its_channels =
      RunToEnd(BinPath("nhms-run"),
               {"--transport", "lcm", "--controller", "pi", "--duration", "1", "--json",
                "--lcm-url", url, "--channel-prefix", kDefaultChannelPrefix},
               {}, 10s);
  EXPECT_EQ(run_on_its_channels.exit_code(), 2) << Describe(run_on_its_channels);
  EXPECT_EQ(CountLines(run_on_its_channels.err), 1) << run_on_its_channels.err;
  EXPECT_EQ(run_on_its_channels.err.rfind(
                "nhms-run: NHMS_SENSOR: another sim publishes there (" + sim_party, 0),
            0u)
      << run_on_its_channels.err;
  EXPECT_TRUE(run_on_its_channels.out.empty()) << run_on_its_channels.out;

  // A rogue controller answering every sensor message, on time and in range, for 1 s.
  constexpr double kRogueU = 9.5;  // pi on the paper scenario never comes near it
  const std::int64_t rogue_session = NewSessionId();
  std::int64_t rogue_sent = 0;
  const sim_status_t before = rig.status().latest();
  {
    const Subscription<sensor_t> rogue(rig.transport(), rig.channels().sensor,
                                       [&](const sensor_t& s) {
                                         command_t c{};
                                         c.utime = s.utime;
                                         c.seq = s.seq;
                                         c.u = kRogueU;
                                         c.controller = "rogue";
                                         c.controller_session = rogue_session;
                                         c.sim_session = s.sim_session;
                                         rig.transport().Publish(rig.channels().command, c);
                                         ++rogue_sent;
                                       });
    rig.For(1s);
  }
  const std::int64_t unpaired_expected = before.commands_unpaired + rogue_sent;
  rig.Until([&] { return rig.status().latest().commands_unpaired >= unpaired_expected; }, 2s);
  const sim_status_t& after = rig.status().latest();

  EXPECT_GE(rogue_sent, 150) << "1 s at 200 Hz";
  EXPECT_EQ(after.commands_unpaired, unpaired_expected) << "every foreign command counted";
  EXPECT_EQ(after.unpaired_controller, "rogue (" + DescribeSession(rogue_session) + ")");
  EXPECT_EQ(after.controller_session, before.controller_session) << "the pair carried on";
  EXPECT_FALSE(after.watchdog_active);
  EXPECT_GE(after.commands_applied - before.commands_applied, (after.steps - before.steps) * 8 / 10)
      << "its controller's commands still reached the valve";
  EXPECT_LT(rig.u_applied_max(), kRogueU) << "a foreign command reached the valve";
  EXPECT_NE(sim.Stderr().find("nhms-sim: NHMS_COMMAND: refusing the commands of controller "
                              "rogue (" +
                              DescribeSession(rogue_session) + "): this sim obeys " + ctrl_party),
            std::string::npos)
      << sim.Stderr();

  sim.Signal(SIGTERM);
  const ProgramResult s = sim.Wait(5s);
  EXPECT_TRUE(s.status.ok()) << Describe(s);
  EXPECT_TRUE(ctrl.Wait(5s).status.ok());
}

}  // namespace
}  // namespace nhms
