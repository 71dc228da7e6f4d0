// Authenticated messages (docs/interfaces.md, authentication) against a forger with the real
// programs over udpm: a rig holding 5 mm while a process without the rig's key answers every
// sensor message first in the name of the paired controller with +u_max, and forges sensor
// messages (seq jumps ahead and back to 0), final statuses and setpoints. Signed, the load stays
// put, the real controller keeps control and every forgery is counted unauthenticated where it
// arrives; the same attack on an --insecure rig moves the load. Ports 7811-7812.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>

#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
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
using test::Describe;
using test::RunToEnd;
using test::UdpmUrl;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr double kSetpoint = 5e-3;             // m
constexpr std::int64_t kSeqJump = 1000000000;  // a forged seq this far ahead
constexpr double kForgedY = 45e-3;             // m, near the end stop, in forged sensors
constexpr double kForgedSetpoint = 40e-3;      // m

// What the forger sent, by kind.
struct Forged {
  std::int64_t commands = 0;
  std::int64_t sensors = 0;
  std::int64_t statuses = 0;
  std::int64_t setpoints = 0;
};

// A rig on the default channels (nhms-sim realtime, nhms-ctrl following setpoints) and a monitor
// beside it; `extra` goes to both programs (--insecure).
class Rig {
 public:
  Rig(const std::string& url, const std::vector<std::string>& extra, bool monitor_signs)
      : url_(url),
        monitor_(url),
        plant_(monitor_, channels_.plant_state,
               [this](const plant_state_t& p) {
                 worst_ = std::max(worst_, std::fabs(p.y - kSetpoint));
                 settled_ = std::fabs(p.y - kSetpoint) < 0.05e-3 ? settled_ + 1 : 0;
               }),
        status_(monitor_, channels_.sim_status),
        states_(monitor_, channels_.controller_state) {
    monitor_.SetDropFilter({});
    // Signed, the monitor takes the rig's own messages only; else it sees the forgeries too.
    if (monitor_signs) test::SignAsTheRig(monitor_);
    std::vector<std::string> sim_args{"--mode", "realtime", "--lcm-url", url};
    std::vector<std::string> ctrl_args{"--controller", "casc-lugre", "--scenario",
                                       "setpoint",     "--lcm-url",  url};
    sim_args.insert(sim_args.end(), extra.begin(), extra.end());
    ctrl_args.insert(ctrl_args.end(), extra.begin(), extra.end());
    sim_ = std::make_unique<BackgroundProgram>(BinPath("nhms-sim"), AtRigPriority(sim_args));
    ctrl_ = std::make_unique<BackgroundProgram>(BinPath("nhms-ctrl"), AtRigPriority(ctrl_args));
  }
  ~Rig() {
    sim_->Signal(SIGTERM);
    ctrl_->Signal(SIGTERM);
  }

  // Paired, at the setpoint and settled there (100 plant states within 0.05 mm).
  ::testing::AssertionResult HoldSetpoint(const std::vector<std::string>& setpoint_extra) {
    if (!Until([&] { return status_.has_message() && !status_.latest().watchdog_active; }, 10s)) {
      return ::testing::AssertionFailure() << "the pair never formed";
    }
    std::vector<std::string> args{"5", "--lcm-url", url_};
    args.insert(args.end(), setpoint_extra.begin(), setpoint_extra.end());
    const test::ProgramResult r = RunToEnd(BinPath("nhms-setpoint"), args);
    if (!r.status.ok()) return ::testing::AssertionFailure() << Describe(r);
    settled_ = 0;
    if (!Until([&] { return settled_ >= 100; }, 20s)) {
      return ::testing::AssertionFailure() << "not settled: y = " << plant_.latest().y;
    }
    worst_ = 0;
    return ::testing::AssertionSuccess();
  }

  bool Until(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    return monitor_.HandleUntil(done, timeout);
  }
  void For(std::chrono::milliseconds time) {
    const auto end = Clock::now() + time;
    Until([&] { return Clock::now() >= end; }, time + 10ms);
  }

  // For `time`: answers every new sensor message of the rig first, as its paired controller,
  // with +u_max; every 10th also forges a sensor message 10^9 ahead and one back at seq 0,
  // every 40th a final status and a setpoint. Signed with no key of the rig's.
  Forged Attack(std::chrono::milliseconds time, double u_max) {
    LcmTransport forger(url_);
    forger.SetDropFilter({});
    Forged sent;
    std::int64_t newest = -1;
    std::int64_t answered = 0;
    Subscription<sensor_t> sensors(forger, channels_.sensor, [&](const sensor_t& s) {
      if (s.seq <= newest || s.seq >= kSeqJump) return;  // its own, looped back
      newest = s.seq;
      command_t c{};
      c.utime = s.utime;
      c.seq = s.seq;
      c.u = u_max;
      c.controller = "casc-lugre";
      c.controller_session = s.controller_session;
      c.sim_session = s.sim_session;
      forger.Publish(channels_.command, c);
      ++sent.commands;
      if (++answered % 10 == 0) {
        for (const std::int64_t seq : {s.seq + kSeqJump, std::int64_t{0}}) {
          sensor_t f = s;
          f.seq = seq;
          f.y = kForgedY;
          forger.Publish(channels_.sensor, f);
          ++sent.sensors;
        }
      }
      if (answered % 40 == 0) {
        sim_status_t f = status_.latest();
        f.finished = true;
        forger.Publish(channels_.sim_status, f);
        ++sent.statuses;
        setpoint_t p{};
        p.position = kForgedSetpoint;
        forger.Publish(channels_.setpoint, p);
        ++sent.setpoints;
      }
    });
    const auto end = Clock::now() + time;
    while (Clock::now() < end) {
      forger.HandleFor(1ms);
      monitor_.Drain();
    }
    return sent;
  }

  BackgroundProgram& sim() { return *sim_; }
  BackgroundProgram& ctrl() { return *ctrl_; }
  const Subscription<sim_status_t>& status() const { return status_; }
  const Subscription<controller_state_t>& states() const { return states_; }
  double worst() const { return worst_; }  // m, |y - setpoint| since the setpoint settled

 private:
  std::string url_;
  ChannelNames channels_;
  LcmTransport monitor_;
  double worst_ = 0;
  int settled_ = 0;
  Subscription<plant_state_t> plant_;
  Subscription<sim_status_t> status_;
  Subscription<controller_state_t> states_;
  std::unique_ptr<BackgroundProgram> sim_;
  std::unique_ptr<BackgroundProgram> ctrl_;
};

class ImpersonationTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(test::MulticastRoutedThroughLoopback()); }
};

TEST_F(ImpersonationTest, AForgerWithoutTheKeyMovesNothingAndEveryForgeryIsCounted) {
  Rig rig(UdpmUrl(7811), {}, /*monitor_signs=*/true);
  ASSERT_TRUE(rig.HoldSetpoint({}));
  const sim_status_t before = rig.status().latest();
  EXPECT_FALSE(before.insecure);

  const Forged sent = rig.Attack(1500ms, before.u_max);
  ASSERT_GE(sent.commands, 200) << "1.5 s at 200 Hz";
  // Every forgery counted where it arrived: the next status and controller state show them all.
  ASSERT_TRUE(rig.Until(
      [&] {
        return rig.status().latest().commands_unauthenticated >= sent.commands &&
               rig.states().latest().sim_status_unauthenticated >= sent.statuses;
      },
      2s))
      << rig.status().latest().commands_unauthenticated << " of " << sent.commands;
  rig.For(500ms);  // and a while after

  std::printf(
      "signed rig: worst |y - 5 mm| %.4f mm under %lld forged commands, %lld sensors, "
      "%lld statuses, %lld setpoints\n",
      rig.worst() * 1e3, static_cast<long long>(sent.commands),
      static_cast<long long>(sent.sensors), static_cast<long long>(sent.statuses),
      static_cast<long long>(sent.setpoints));
  EXPECT_LT(rig.worst(), 0.2e-3) << "the load moved under the attack";
  ASSERT_FALSE(rig.sim().Exited()) << rig.sim().Wait().err;
  ASSERT_FALSE(rig.ctrl().Exited())
      << "a forged final status or sensor ended it: " << rig.ctrl().Wait().err;
  const sim_status_t& after = rig.status().latest();
  EXPECT_EQ(after.controller_session, before.controller_session) << "the same partner";
  EXPECT_FALSE(after.watchdog_active);
  EXPECT_EQ(after.commands_unpaired, 0);
  EXPECT_GE(after.commands_applied - before.commands_applied, (after.steps - before.steps) * 8 / 10)
      << "the real controller's commands still reached the valve";
  EXPECT_EQ(after.commands_unauthenticated, sent.commands);
  EXPECT_EQ(after.sensors_unauthenticated, sent.sensors);
  EXPECT_NE(after.unauthenticated_sender.find("NHMS_"), std::string::npos);
  EXPECT_NE(after.unauthenticated_sender.find(": claims "), std::string::npos)
      << after.unauthenticated_sender;

  const controller_state_t& state = rig.states().latest();
  EXPECT_FALSE(state.insecure);
  EXPECT_EQ(state.controller_session, after.controller_session);
  EXPECT_EQ(state.sensors_unauthenticated, sent.sensors);
  EXPECT_EQ(state.sim_status_unauthenticated, sent.statuses);
  EXPECT_EQ(state.setpoints_unauthenticated, sent.setpoints);
  EXPECT_NE(state.unauthenticated_sender.find(": claims "), std::string::npos)
      << state.unauthenticated_sender;
  EXPECT_EQ(state.setpoints_refused, 0) << "the forged setpoint never reached the scenario";

  const std::string sim_err = rig.sim().Stderr();
  EXPECT_NE(sim_err.find("nhms-sim: NHMS_COMMAND: refusing messages whose MAC does not check"),
            std::string::npos)
      << sim_err;
  EXPECT_LE(test::CountLines(sim_err), 2) << "one line a channel, not one a forgery: " << sim_err;
}

TEST_F(ImpersonationTest, TheSameAttackOnAnInsecureRigMovesTheLoad) {
  Rig rig(UdpmUrl(7812), {"--insecure"}, /*monitor_signs=*/false);
  ASSERT_TRUE(rig.HoldSetpoint({"--insecure"}));
  const sim_status_t before = rig.status().latest();
  EXPECT_TRUE(before.insecure);
  EXPECT_NE(rig.sim().Stderr().find("nhms-sim: INSECURE (--insecure)"), std::string::npos);
  EXPECT_NE(rig.ctrl().Stderr().find("nhms-ctrl: INSECURE (--insecure)"), std::string::npos);

  const Forged sent = rig.Attack(1500ms, before.u_max);
  rig.For(200ms);
  std::printf("insecure rig: worst |y - 5 mm| %.4f mm under %lld forged commands\n",
              rig.worst() * 1e3, static_cast<long long>(sent.commands));
  EXPECT_GT(rig.worst(), 1e-3) << "unsigned, the forgeries must move the load";
}

}  // namespace
}  // namespace nhms
