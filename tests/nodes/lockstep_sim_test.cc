// Lockstep over memq:// (nodes/lockstep_sim.h): the in-process closed loop bit for bit (also with
// lost packets and a foreign controller), its give-up, refused commands, a clean stop.
#include "nhms/nodes/lockstep_sim.h"

#include <chrono>
#include <cmath>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/nodes/control_responder.h"
#include "nhms/nodes/sim_node.h"

#include "nodes/loop_over_memq.h"

namespace nhms {
namespace {

using namespace std::chrono_literals;

struct LockstepCase {
  std::string controller;
  bool ideal;
  double drop_rate;
};

void PrintTo(const LockstepCase& c, std::ostream* out) {
  *out << c.controller << (c.ideal ? ", ideal inner loop" : "") << ", drop rate " << c.drop_rate;
}

class LockstepOverMemq : public LoopOverMemq, public ::testing::WithParamInterface<LockstepCase> {};

TEST_P(LockstepOverMemq, GivesTheInProcessLoopBitForBit) {
  const LockstepCase& c = GetParam();
  constexpr double kDuration = 1.5;
  ListenToStatus();
  TraceListener listener(transport_, channels_);
  const auto node = MakeControlNode(c.controller, "paper", Config());
  ControlResponderOptions responder_options;
  responder_options.ideal_inner_loop = c.ideal;  // as nhms-run tells nhms-ctrl
  ControlResponder responder(transport_, channels_, *node, c.controller, responder_options);
  SimOptions options;
  options.period_s = Config().period;
  options.duration_s = kDuration;
  options.ideal_inner_loop = c.ideal;
  SimNode sim(*plant_, transport_, channels_, "lockstep", options);
  if (c.drop_rate > 0) {
    transport_.SetDropFilter({c.drop_rate, 5, {channels_.sensor, channels_.command}});
  }
  LockstepOptions lockstep;
  lockstep.timeout = std::chrono::milliseconds(1);

  EXPECT_EQ(RunLockstep(sim, lockstep), 300);
  transport_.Drain();  // the final status

  const std::vector<RunTrace> traces = listener.Traces();
  ASSERT_EQ(traces.size(), 1u);
  ExpectSameTrace(traces[0], InProcess(c.controller, kDuration, c.ideal));
  ASSERT_FALSE(status_log_.empty());
  const sim_status_t& last = status_log_.back();
  EXPECT_TRUE(last.finished);
  EXPECT_EQ(last.mode, "lockstep");
  EXPECT_EQ(static_cast<bool>(last.ideal_inner_loop), c.ideal);
  EXPECT_EQ(last.steps, 300);
  EXPECT_EQ(last.commands_applied, 300);
  EXPECT_EQ(last.utime, 1'500'000);
  EXPECT_EQ(last.sensors_sent, 300 + last.sensor_repeats);
  if (c.drop_rate > 0) {
    // Every loss was recovered: a repeat per lost sensor or command message, the controller
    // answering repeats from its cache (a second Step would have changed the numbers above).
    EXPECT_GT(last.sensor_repeats, 30);
    EXPECT_GT(responder.stats().repeats_answered, 0);
    EXPECT_GT(transport_.stats().dropped, 30);
  } else {
    EXPECT_EQ(last.sensor_repeats, 0);
    EXPECT_EQ(responder.stats().repeats_answered, 0);
  }
  EXPECT_EQ(responder.stats().answered, 300);
  EXPECT_EQ(last.commands_non_finite + last.commands_out_of_range + last.commands_foreign, 0);
}

INSTANTIATE_TEST_SUITE_P(Controllers, LockstepOverMemq,
                         ::testing::Values(LockstepCase{"casc-lugre", false, 0},
                                           LockstepCase{"casc", false, 0},
                                           LockstepCase{"pi", false, 0},
                                           LockstepCase{"casc-lugre", true, 0},
                                           LockstepCase{"casc-lugre", false, 0.2}),
                         [](const auto& info) {
                           std::string name = info.param.controller +
                                              (info.param.ideal ? "_ideal" : "_real") +
                                              (info.param.drop_rate > 0 ? "_lossy" : "");
                           for (char& ch : name) ch = ch == '-' ? '_' : ch;
                           return name;
                         });

TEST_F(LoopOverMemq, LockstepGivesUpOnASilentControllerAfterItsRetries) {
  ListenToStatus();
  SimOptions options;
  options.duration_s = 1;
  SimNode sim(*plant_, transport_, channels_, "lockstep", options);
  LockstepOptions lockstep;
  lockstep.timeout = std::chrono::milliseconds(2);
  lockstep.retries = 5;
  try {
    RunLockstep(sim, lockstep);
    FAIL() << "a silent controller must end the run";
  } catch (const RuntimeFault& e) {
    EXPECT_STREQ(e.what(), "lockstep: no command for seq 0 at t=0 s after 5 repeats");
  }
  transport_.Drain();
  ASSERT_FALSE(status_log_.empty());
  EXPECT_TRUE(status_log_.back().finished);  // the controller, if any, is told to leave
  EXPECT_EQ(status_log_.back().sensors_sent, 6);
  EXPECT_EQ(status_log_.back().sensor_repeats, 5);
  EXPECT_EQ(status_log_.back().steps, 0);
}

// A controller that answers with voltages the valve must never get: the sim takes them as lost
// packets and, at the end of its retries, says what it refused.
TEST_F(LoopOverMemq, LockstepNeverAppliesARefusedCommand) {
  ListenToStatus();
  const double u_max = plant_->parameters().u_max;
  const std::vector<double> bad = {kNaN, kInf, -kInf, 1.5 * u_max, -1.0001 * u_max};
  std::size_t answers = 0;
  Subscription<sensor_t> faulty(transport_, channels_.sensor, [&](const sensor_t& s) {
    const double u = bad[answers++ % bad.size()];
    transport_.Publish(channels_.command, Answer(s, u));
  });
  SimOptions options;
  options.duration_s = 1;
  SimNode sim(*plant_, transport_, channels_, "lockstep", options);
  LockstepOptions lockstep;
  lockstep.timeout = std::chrono::milliseconds(2);
  lockstep.retries = 9;
  try {
    RunLockstep(sim, lockstep);
    FAIL() << "no valid command ever came";
  } catch (const RuntimeFault& e) {
    EXPECT_STREQ(e.what(),
                 "lockstep: no command for seq 0 at t=0 s after 9 repeats (refused so far: 6 "
                 "non-finite, 4 out of range, 0 foreign)");
  }
  transport_.Drain();
  const sim_status_t& last = status_log_.back();
  EXPECT_EQ(last.commands_received, 10);
  EXPECT_EQ(last.commands_non_finite, 6);
  EXPECT_EQ(last.commands_out_of_range, 4);
  EXPECT_EQ(last.commands_applied, 0);
  EXPECT_EQ(last.steps, 0);
  EXPECT_EQ(last.u_applied, 0.0);
}

// Isolation in lockstep: once the sim has paired with its controller, a second controller answering
// every sensor message first, with a voltage the valve could take, is counted, named and never
// applied; the run is the in-process one bit for bit. Its controller never sees a sensor message
// naming another partner, and the sim's messages carry both sessions.
TEST_F(LoopOverMemq, AForeignControllerIsCountedAndNamedAndNeverObeyed) {
  ListenToStatus();
  constexpr double kDuration = 0.5;
  constexpr double kRogueU = 9.5;  // in range; pi on the paper scenario never comes near it
  constexpr std::int64_t kRogue = 0x7e57;
  std::int64_t rogue_sent = 0;
  std::int64_t sensors_naming_the_partner = 0;
  TraceListener listener(transport_, channels_);
  const auto node = MakeControlNode("pi", "paper", Config());
  std::unique_ptr<ControlResponder> responder;
  // Subscribed before the responder: its answers go out first.
  Subscription<sensor_t> rogue(transport_, channels_.sensor, [&](const sensor_t& s) {
    if (responder && s.controller_session == responder->session()) ++sensors_naming_the_partner;
    if (s.seq < 5) return;  // the pair is made on sensor 0
    command_t c = Command(s.seq, kRogueU, 0, s.sim_session, kRogue);
    c.controller = "rogue";
    transport_.Publish(channels_.command, c);
    ++rogue_sent;
  });
  responder = std::make_unique<ControlResponder>(transport_, channels_, *node, "pi");
  SimOptions options;
  options.period_s = Config().period;
  options.duration_s = kDuration;
  SimNode sim(*plant_, transport_, channels_, "lockstep", options);
  LockstepOptions lockstep;
  lockstep.timeout = std::chrono::milliseconds(5);
  EXPECT_EQ(RunLockstep(sim, lockstep), 100);
  transport_.Drain();

  const std::vector<RunTrace> traces = listener.Traces();
  ASSERT_EQ(traces.size(), 1u);
  ExpectSameTrace(traces[0], InProcess("pi", kDuration, false));
  const sim_status_t& last = status_log_.back();
  EXPECT_EQ(last.sim_session, sim.session());
  EXPECT_EQ(last.controller_session, responder->session());
  EXPECT_EQ(last.commands_unpaired, rogue_sent);
  EXPECT_EQ(last.commands_applied, 100);
  EXPECT_EQ(last.unpaired_controller.rfind("rogue (pid 0, session 0000000000007e57)", 0), 0u)
      << last.unpaired_controller;
  for (const sim_status_t& s : status_log_) EXPECT_NE(s.u_applied, kRogueU);
  EXPECT_GE(sensors_naming_the_partner, 99) << "every sensor message after the first";
  EXPECT_EQ(responder->served_sim(), sim.session());
  EXPECT_EQ(responder->stats().answered, 100);
}

TEST_F(LoopOverMemq, LockstepStopsCleanlyWhenAsked) {
  ListenToStatus();
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponder responder(transport_, channels_, *node, "pi");
  SimOptions options;  // no duration: until stopped
  options.stop_requested = [&] { return responder.stats().answered >= 50; };
  SimNode sim(*plant_, transport_, channels_, "lockstep", options);
  const std::int64_t steps = RunLockstep(sim, {});
  transport_.Drain();
  EXPECT_GE(steps, 49);
  EXPECT_LE(steps, 50);
  EXPECT_TRUE(status_log_.back().finished);
  EXPECT_EQ(status_log_.back().steps, steps);
}

TEST_F(LoopOverMemq, SimRefusesARateOffTheMujocoGrid) {
  SimOptions options;
  options.period_s = 1.0 / 300;  // 3.33 ms: not a whole number of 0.25 ms steps
  EXPECT_THROW(SimNode(*plant_, transport_, channels_, "lockstep", options), InputError);
  options.period_s = 0.005;
  options.duration_s = 0.001;  // less than one period
  EXPECT_THROW(SimNode(*plant_, transport_, channels_, "lockstep", options), InputError);
}

}  // namespace
}  // namespace nhms
