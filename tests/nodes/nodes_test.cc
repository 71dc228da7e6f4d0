// The two ends of the LCM loop in one process over memq://: the command gate's verdicts, lockstep
// giving the in-process closed loop bit for bit (also with lost packets), its give-up, the
// realtime watchdog and fault counts, and the controller end's cache, reset and setpoints.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "nhms/nodes/control_node.h"
#include "nhms/control/controller_config.h"
#include "nhms/core/errors.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/experiment/trace_assembler.h"
#include "nhms/nodes/command_gate.h"
#include "nhms/nodes/control_responder.h"
#include "nhms/nodes/lockstep_sim.h"
#include "nhms/nodes/realtime_sim.h"
#include "nhms/nodes/sim_node.h"
#include "nhms/plant/plant.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

namespace nhms {
namespace {

const std::string kModel = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";
const std::string kConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const ControllerConfig& Config() {
  static const ControllerConfig config = LoadControllerConfig(kConfig);
  return config;
}

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Sessions of a sim and two controllers for the gate's tests (any non-zero ids).
constexpr std::int64_t kGateSim = 0x1111, kCtrlA = 0xaaaa, kCtrlB = 0xbbbb;

command_t Command(std::int64_t seq, double u, double p_l = 0, std::int64_t sim_session = kGateSim,
                  std::int64_t controller_session = kCtrlA) {
  command_t c{};
  c.seq = seq;
  c.utime = seq * 5000;
  c.u = u;
  c.p_l_desired = p_l;
  c.controller = "test";
  c.controller_session = controller_session;
  c.sim_session = sim_session;
  return c;
}

// A test controller's answer to a sensor message of a SimNode.
command_t Answer(const sensor_t& sensor, double u) {
  return Command(sensor.seq, u, 0, sensor.sim_session);
}

// ---------------------------------------------------------------------------------------------
// CommandGate

TEST(CommandGateTest, JudgesEachCommandAgainstTheSensorsSentAndTheCommandsTaken) {
  CommandGate gate(10.0, kGateSim, 50ms);
  const Clock::time_point now = Clock::now();
  EXPECT_EQ(gate.Judge(Command(0, 1.0), now), CommandVerdict::kForeign);  // nothing published yet
  gate.SensorPublished(0);
  EXPECT_EQ(gate.Judge(Command(0, 1.0), now), CommandVerdict::kOnTime);
  EXPECT_EQ(gate.Judge(Command(0, 1.0), now), CommandVerdict::kStale);  // the answer to a repeat
  EXPECT_EQ(gate.Judge(Command(1, 1.0), now), CommandVerdict::kForeign);  // sensor 1 not sent
  EXPECT_EQ(gate.Judge(Command(-1, 1.0), now), CommandVerdict::kForeign);
  gate.SensorPublished(1);
  gate.SensorPublished(2);
  EXPECT_EQ(gate.Judge(Command(1, 2.0), now), CommandVerdict::kLate);   // one period behind, first
  EXPECT_EQ(gate.Judge(Command(0, 2.0), now), CommandVerdict::kOutOfOrder);
  EXPECT_EQ(gate.Judge(Command(2, 10.0), now), CommandVerdict::kOnTime);  // |u| = u_max is in range
  gate.SensorPublished(3);
  gate.SensorPublished(4);
  gate.SensorPublished(5);
  EXPECT_EQ(gate.Judge(Command(3, 0.0), now), CommandVerdict::kStale);  // two periods behind
  EXPECT_EQ(gate.Judge(Command(5, kNaN), now), CommandVerdict::kNonFinite);
  EXPECT_EQ(gate.Judge(Command(5, 0.0, kInf), now), CommandVerdict::kNonFinite);
  EXPECT_EQ(gate.Judge(Command(5, -kInf), now), CommandVerdict::kNonFinite);
  EXPECT_EQ(gate.Judge(Command(5, 10.5), now), CommandVerdict::kOutOfRange);
  EXPECT_EQ(gate.Judge(Command(5, -1e9), now), CommandVerdict::kOutOfRange);
  EXPECT_EQ(gate.Judge(Command(5, -9.99), now), CommandVerdict::kOnTime);  // refusals took nothing

  const CommandCounts& c = gate.counts();
  EXPECT_EQ(c.received, 15);
  EXPECT_EQ(c.on_time, 3);
  EXPECT_EQ(c.late, 1);
  EXPECT_EQ(c.stale, 2);
  EXPECT_EQ(c.out_of_order, 1);
  EXPECT_EQ(c.foreign, 3);
  EXPECT_EQ(c.non_finite, 3);
  EXPECT_EQ(c.out_of_range, 2);
  EXPECT_EQ(c.received, c.on_time + c.late + c.stale + c.out_of_order + c.foreign + c.non_finite +
                            c.out_of_range + c.for_other_sim + c.unpaired);
}

// Isolation: the first controller taken is the partner; another is refused and counted until
// the partner has been silent past the takeover time; a command for another sim never counts.
TEST(CommandGateTest, ObeysOnlyThePairedControllerUntilItFallsSilent) {
  CommandGate gate(10.0, kGateSim, 50ms);
  const Clock::time_point t0 = Clock::now();
  gate.SensorPublished(0);
  EXPECT_EQ(gate.partner(), 0);
  EXPECT_EQ(gate.Judge(Command(0, 1.0, 0, kGateSim, kCtrlB), t0), CommandVerdict::kOnTime);
  EXPECT_EQ(gate.partner(), kCtrlB) << "the first one taken pairs";
  gate.SensorPublished(1);
  EXPECT_EQ(gate.Judge(Command(1, 1.0, 0, kGateSim, kCtrlA), t0 + 1ms), CommandVerdict::kUnpaired);
  EXPECT_EQ(gate.Judge(Command(1, 1.0, 0, 0x2222, kCtrlB), t0 + 1ms), CommandVerdict::kForOtherSim);
  EXPECT_EQ(gate.Judge(Command(1, 1.0, 0, kGateSim, kCtrlB), t0 + 2ms), CommandVerdict::kOnTime);
  gate.ReleaseSilentPartner(t0 + 2ms + 50ms);
  EXPECT_EQ(gate.partner(), kCtrlB) << "silent for the takeover time, not longer";
  gate.SensorPublished(2);
  EXPECT_EQ(gate.Judge(Command(2, 1.0, 0, kGateSim, kCtrlA), t0 + 40ms), CommandVerdict::kUnpaired)
      << "refused commands do not reset the partner's silence";
  gate.ReleaseSilentPartner(t0 + 2ms + 51ms);
  EXPECT_EQ(gate.partner(), 0);
  EXPECT_EQ(gate.Judge(Command(2, 1.0, 0, kGateSim, kCtrlA), t0 + 60ms), CommandVerdict::kOnTime);
  EXPECT_EQ(gate.partner(), kCtrlA) << "the next one took over";
  EXPECT_EQ(gate.counts().unpaired, 2);
  EXPECT_EQ(gate.counts().for_other_sim, 1);
  gate.Reset();
  EXPECT_EQ(gate.partner(), 0);
}

TEST(CommandGateTest, RefusesAMeaninglessRange) {
  EXPECT_THROW(CommandGate(0.0, kGateSim, 50ms), InputError);
  EXPECT_THROW(CommandGate(kNaN, kGateSim, 50ms), InputError);
  EXPECT_THROW(CommandGate(10.0, kGateSim, 0ms), InputError);
}

// ---------------------------------------------------------------------------------------------
// Lockstep over memq://: sim and controller share one transport, whose handling drives both.

class LoopOverMemq : public ::testing::Test {
 protected:
  LoopOverMemq() : transport_("memq://"), plant_(Plant::FromFile(kModel)) {
    transport_.SetDropFilter({});
  }

  // Collects everything the sim publishes about itself.
  void ListenToStatus() {
    statuses_ = std::make_unique<Subscription<sim_status_t>>(
        transport_, channels_.sim_status,
        [this](const sim_status_t& s) { status_log_.push_back(s); });
  }

  LcmTransport transport_;
  ChannelNames channels_{"TEST_"};
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Subscription<sim_status_t>> statuses_;
  std::vector<sim_status_t> status_log_;
};

// The trace the LCM loop leaves, as nhms-run assembles it.
class TraceListener {
 public:
  TraceListener(LcmTransport& transport, const ChannelNames& channels)
      : sensors_(transport, channels.sensor, [this](const sensor_t& m) { assembler_.AddSensor(m); }),
        states_(transport, channels.controller_state,
                [this](const controller_state_t& m) { assembler_.AddControllerState(m); }) {}
  std::vector<RunTrace> Traces() const { return assembler_.Traces(); }

 private:
  TraceAssembler assembler_{"lcm"};
  Subscription<sensor_t> sensors_;
  Subscription<controller_state_t> states_;
};

void ExpectSameTrace(const RunTrace& lcm, const RunTrace& inproc) {
  ASSERT_EQ(lcm.samples.size(), inproc.samples.size());
  for (std::size_t k = 0; k < lcm.samples.size(); ++k) {
    const TraceSample& a = lcm.samples[k];
    const TraceSample& b = inproc.samples[k];
    ASSERT_EQ(a.sensor.t, b.sensor.t) << "k = " << k;
    ASSERT_EQ(a.sensor.y, b.sensor.y) << "k = " << k;
    ASSERT_EQ(a.sensor.v, b.sensor.v) << "k = " << k;
    ASSERT_EQ(a.sensor.p_a, b.sensor.p_a) << "k = " << k;
    ASSERT_EQ(a.sensor.p_b, b.sensor.p_b) << "k = " << k;
    ASSERT_EQ(a.controller.u, b.controller.u) << "k = " << k;
    ASSERT_EQ(a.controller.p_l_desired, b.controller.p_l_desired) << "k = " << k;
    ASSERT_EQ(a.controller.reference.y, b.controller.reference.y) << "k = " << k;
    ASSERT_EQ(a.controller.rho_hat, b.controller.rho_hat) << "k = " << k;
  }
}

RunTrace InProcess(const std::string& controller, double duration, bool ideal) {
  const auto plant = Plant::FromFile(kModel);
  const auto node = MakeControlNode(controller, "paper", Config());
  ClosedLoopOptions options;
  options.duration_s = duration;
  options.ideal_inner_loop = ideal;
  return RunClosedLoop(*plant, *node, options);
}

struct LockstepCase {
  std::string controller;
  bool ideal;
  double drop_rate;
};

void PrintTo(const LockstepCase& c, std::ostream* out) {
  *out << c.controller << (c.ideal ? ", ideal inner loop" : "") << ", drop rate " << c.drop_rate;
}

class LockstepOverMemq : public LoopOverMemq,
                         public ::testing::WithParamInterface<LockstepCase> {};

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

INSTANTIATE_TEST_SUITE_P(
    Controllers, LockstepOverMemq,
    ::testing::Values(LockstepCase{"casc-lugre", false, 0}, LockstepCase{"casc", false, 0},
                      LockstepCase{"pi", false, 0}, LockstepCase{"casc-lugre", true, 0},
                      LockstepCase{"casc-lugre", false, 0.2}),
    [](const auto& info) {
      std::string name = info.param.controller + (info.param.ideal ? "_ideal" : "_real") +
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

// The controller end: a sim that obeys another controller is never answered. A newcomer is
// refused (InputError); a partner the sim let go is told so (RuntimeFault). Another sim's
// sensor messages are counted, not answered, and its final status does not end the run.
TEST_F(LoopOverMemq, AControllerNeverAnswersASimPairedWithAnother) {
  std::int64_t commands = 0;
  const Subscription<command_t> command_count(transport_, channels_.command,
                                              [&](const command_t&) { ++commands; });
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponder responder(transport_, channels_, *node, "pi");
  const auto send = [&](std::int64_t seq, std::int64_t sim, std::int64_t partner) {
    SensorSample sample;
    sample.t = seq * 0.005;
    sensor_t s = ToSensorMessage(sample, seq);
    s.sim_session = sim;
    s.controller_session = partner;
    transport_.Publish(channels_.sensor, s);
    transport_.Drain();
  };
  try {
    send(0, kGateSim, kCtrlB);
    FAIL() << "a sim paired with another controller";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("TEST_SENSOR: the sim there (pid 0, session "
                                          "0000000000001111) obeys another controller (pid 0, "
                                          "session 000000000000bbbb): refusing to be a second "
                                          "controller",
                                          0),
              0u)
        << e.what();
  }
  EXPECT_EQ(commands, 0);

  send(0, kGateSim, 0);  // unpaired: answered
  send(1, kGateSim, responder.session());
  EXPECT_EQ(commands, 2);
  EXPECT_EQ(responder.served_sim(), kGateSim);
  send(2, 0x2222, 0);  // another sim, while the served one is alive
  EXPECT_EQ(commands, 2);
  EXPECT_EQ(responder.stats().sensors_other_sim, 1);
  sim_status_t other_final{};
  other_final.sim_session = 0x2222;
  other_final.finished = true;
  transport_.Publish(channels_.sim_status, other_final);
  transport_.Drain();
  EXPECT_FALSE(responder.finished()) << "another sim's final status";
  EXPECT_THROW(send(2, kGateSim, kCtrlB), RuntimeFault) << "the sim let it go and took another";
  EXPECT_EQ(commands, 2);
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

// ---------------------------------------------------------------------------------------------
// Realtime over memq://, at twice the wall clock: a test controller that answers, falls silent,
// answers with garbage, and comes back.

TEST_F(LoopOverMemq, RealtimeWatchdogCentresTheValveWhileCommandsStopAndLetsGo) {
  ListenToStatus();
  constexpr double kFactor = 2;
  constexpr int kWatchdogMs = 40;
  constexpr int kSilentFrom = 80, kSilentTo = 160, kPeriods = 240;
  const double u_max = plant_->parameters().u_max;
  std::vector<std::int64_t> answered;
  Clock::time_point last_answer_before_silence;
  Clock::time_point trip_seen;
  const Subscription<sim_status_t> trip_watch(transport_, channels_.sim_status,
                                              [&](const sim_status_t& s) {
    if (s.watchdog_trips == 1 && trip_seen == Clock::time_point()) trip_seen = Clock::now();
  });
  Subscription<sensor_t> controller(transport_, channels_.sensor, [&](const sensor_t& s) {
    if (s.seq >= 40 && s.seq < 50) transport_.Publish(channels_.command, Answer(s, kNaN));
    if (s.seq >= 50 && s.seq < 54) {  // only garbage: these periods go without an answer
      transport_.Publish(channels_.command, Answer(s, 2 * u_max));
      return;
    }
    if (s.seq >= kSilentFrom && s.seq < kSilentTo) {
      // Silent but for refused commands: they must not keep the watchdog away.
      if (s.seq % 4 == 0) transport_.Publish(channels_.command, Answer(s, kInf));
      return;
    }
    transport_.Publish(channels_.command, Answer(s, 0.5 + 1e-3 * s.seq));
    answered.push_back(s.seq);
    if (s.seq == kSilentFrom - 1) last_answer_before_silence = Clock::now();
  });
  SimOptions options;
  options.period_s = 0.005;
  options.duration_s = kPeriods * 0.005;
  SimNode sim(*plant_, transport_, channels_, "realtime", options);
  RealtimeOptions realtime;
  realtime.realtime_factor = kFactor;
  realtime.watchdog = std::chrono::milliseconds(kWatchdogMs);

  EXPECT_EQ(RunRealtime(sim, realtime), kPeriods);
  transport_.Drain();

  const sim_status_t& last = status_log_.back();
  EXPECT_TRUE(last.finished);
  EXPECT_EQ(last.mode, "realtime");
  EXPECT_EQ(last.steps, kPeriods);
  EXPECT_EQ(last.watchdog_trips, 1);
  EXPECT_FALSE(last.watchdog_active);
  EXPECT_EQ(last.commands_non_finite, 10 + (kSilentTo - kSilentFrom) / 4);
  EXPECT_EQ(last.commands_out_of_range, 4);
  EXPECT_EQ(last.commands_missing, 4 + (kSilentTo - kSilentFrom));
  EXPECT_EQ(last.commands_applied, static_cast<std::int64_t>(answered.size()));
  EXPECT_EQ(last.commands_late + last.commands_stale + last.commands_out_of_order, 0);
  EXPECT_NEAR(last.realtime_factor, kFactor, 0.2);

  // The watchdog's two changes, each published as it happened.
  const sim_status_t* trip = nullptr;
  const sim_status_t* recovery = nullptr;
  bool active = true;  // until the first command
  for (const sim_status_t& s : status_log_) {
    EXPECT_TRUE(std::isfinite(s.u_applied) && std::fabs(s.u_applied) <= u_max) << s.u_applied;
    if (s.watchdog_active && !active && trip == nullptr) trip = &s;
    if (!s.watchdog_active && active && trip != nullptr) recovery = &s;
    active = s.watchdog_active;
  }
  ASSERT_NE(trip, nullptr);
  ASSERT_NE(recovery, nullptr);
  EXPECT_EQ(trip->u_applied, 0.0);  // spool centred
  EXPECT_EQ(trip->watchdog_trips, 1);
  // It took over once the watchdog's time had passed on the wall clock since the last command
  // taken, never before, and within about a period after (the slack is for a loaded machine).
  const double silent_ms =
      std::chrono::duration<double, std::milli>(trip_seen - last_answer_before_silence).count();
  EXPECT_GE(silent_ms, kWatchdogMs);
  EXPECT_LE(silent_ms, kWatchdogMs + 30);
  EXPECT_GT(trip->utime, kSilentFrom * 5000);
  // The first answer after the silence put the controller back in charge at once.
  EXPECT_EQ(recovery->utime, (kSilentTo + 1) * 5000);
  EXPECT_DOUBLE_EQ(recovery->u_applied, 0.5 + 1e-3 * kSilentTo);
}

TEST_F(LoopOverMemq, RealtimeRefusesNonsenseOptions) {
  SimNode sim(*plant_, transport_, channels_, "realtime", {});
  RealtimeOptions realtime;
  realtime.realtime_factor = 0;
  EXPECT_THROW(RunRealtime(sim, realtime), InputError);
  realtime.realtime_factor = 1;
  realtime.watchdog = std::chrono::milliseconds(0);
  EXPECT_THROW(RunRealtime(sim, realtime), InputError);
}

// ---------------------------------------------------------------------------------------------
// The controller end.

class ResponderOverMemq : public LoopOverMemq {
 protected:
  ResponderOverMemq()
      : commands_(transport_, channels_.command,
                  [this](const command_t& c) { command_log_.push_back(c); }) {}

  sensor_t Sensor(std::int64_t seq, double y = 0) {
    SensorSample s;
    s.t = seq * 0.005;
    s.y = y;
    s.p_a = s.p_b = 50e5;
    return ToSensorMessage(s, seq);
  }
  void Send(const sensor_t& sensor) {
    transport_.Publish(channels_.sensor, sensor);
    transport_.Drain();
  }

  Subscription<command_t> commands_;
  std::vector<command_t> command_log_;
};

TEST_F(ResponderOverMemq, ARepeatedSeqGetsTheCachedAnswerWithoutASecondStep) {
  const auto node = MakeControlNode("casc-lugre", "paper", Config());
  const auto reference = MakeControlNode("casc-lugre", "paper", Config());
  ControlResponder responder(transport_, channels_, *node, "casc-lugre");
  for (std::int64_t k = 0; k < 900; ++k) {
    const sensor_t s = Sensor(k, 1e-6 * k);
    Send(s);
    if (k % 3 == 0) Send(s);  // the sim repeated it
    const ControlOutput expected = reference->Step(ToSensorSample(s));
    ASSERT_EQ(command_log_.back().seq, k);
    ASSERT_EQ(command_log_.back().utime, s.utime);
    ASSERT_EQ(command_log_.back().u, expected.u) << "k = " << k;
    ASSERT_EQ(command_log_.back().p_l_desired, expected.p_l_desired) << "k = " << k;
  }
  EXPECT_EQ(command_log_.back().controller, "casc-lugre");
  EXPECT_EQ(responder.stats().answered, 900);
  EXPECT_EQ(responder.stats().repeats_answered, 300);
  EXPECT_EQ(command_log_.size(), 1200u);
}

TEST_F(ResponderOverMemq, SeqBackToZeroIsANewRunAndOldOrBadSensorsAreIgnored) {
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponder responder(transport_, channels_, *node, "pi");
  for (std::int64_t k = 0; k < 1000; ++k) Send(Sensor(k));
  const command_t first_run_late = command_log_.back();
  Send(Sensor(500));  // older than the last answered: ignored
  sensor_t broken = Sensor(1000);
  broken.y = kNaN;
  Send(broken);  // not finite: ignored
  EXPECT_EQ(command_log_.size(), 1000u);
  EXPECT_EQ(responder.stats().sensors_old, 1);
  EXPECT_EQ(responder.stats().sensors_refused, 1);

  for (std::int64_t k = 0; k < 1000; ++k) Send(Sensor(k));  // the sim started over
  EXPECT_EQ(responder.stats().runs, 2);
  EXPECT_EQ(command_log_.back().u, first_run_late.u);  // the node was reset: the same answers
  EXPECT_FALSE(responder.finished());
}

TEST_F(ResponderOverMemq, FinishesOnTheSimsFinalStatusOrPastItsDuration) {
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponder responder(transport_, channels_, *node, "pi", {/*duration_s=*/0.1});
  sim_status_t status{};
  status.finished = true;
  status.control_period = 0.005;  // the controller's: a status that disagrees is refused
  transport_.Publish(channels_.sim_status, status);
  transport_.Drain();
  EXPECT_FALSE(responder.finished()) << "a final status before any answer is another run's";
  for (std::int64_t k = 0; k < 20; ++k) Send(Sensor(k));
  EXPECT_FALSE(responder.finished());
  Send(Sensor(20));  // t = 0.1 s: past the duration, not answered
  EXPECT_EQ(responder.stats().answered, 20);
  EXPECT_TRUE(responder.finished());

  const auto other = MakeControlNode("pi", "paper", Config());
  ControlResponder served(transport_, channels_, *other, "pi");
  Send(Sensor(0));
  transport_.Publish(channels_.sim_status, status);
  transport_.Drain();
  EXPECT_TRUE(served.finished());
}

TEST_F(ResponderOverMemq, FollowsFiniteSetpointsAndRefusesTheRest) {
  const auto node = MakeControlNode("casc-lugre", "setpoint", Config());
  ControlResponderOptions options;
  options.follow_setpoints = true;
  ControlResponder responder(transport_, channels_, *node, "casc-lugre", options);
  setpoint_t setpoint{};
  setpoint.position = 0.005;
  transport_.Publish(channels_.setpoint, setpoint);
  setpoint.position = kNaN;
  transport_.Publish(channels_.setpoint, setpoint);
  setpoint.position = kInf;
  transport_.Publish(channels_.setpoint, setpoint);
  const std::uint8_t garbage[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  transport_.PublishBytes(channels_.setpoint, garbage, sizeof garbage);
  transport_.Drain();
  EXPECT_EQ(responder.stats().setpoints_taken, 1);
  EXPECT_EQ(responder.stats().setpoints_refused, 2);
  EXPECT_EQ(responder.setpoints_undecodable(), 1);
  EXPECT_EQ(node->scenario().RawReference(0), 0.005);  // the finite one, and it held

  // The filtered reference heads for it.
  for (std::int64_t k = 0; k < 200; ++k) Send(Sensor(k));
  EXPECT_NEAR(node->state().reference.y, 0.005, 1e-5);
}

// docs/control.md "Setpoints": beyond the stroke less its margin (here 48 mm) is refused like a
// non-finite target, counted in the controller state, and the load stays at the last valid one.
TEST_F(LoopOverMemq, SetpointsBeyondTheStrokeAreRefusedCountedAndTheLoadHolds) {
  TraceListener listener(transport_, channels_);
  std::vector<controller_state_t> states;
  Subscription<controller_state_t> state_log(
      transport_, channels_.controller_state,
      [&](const controller_state_t& m) { states.push_back(m); });
  const auto node = MakeControlNode("casc-lugre", "setpoint", Config());
  ControlResponderOptions options;
  options.follow_setpoints = true;
  ControlResponder responder(transport_, channels_, *node, "casc-lugre", options);
  setpoint_t setpoint{};
  for (const double target : {0.005, 0.080, 1e300}) {
    setpoint.position = target;
    transport_.Publish(channels_.setpoint, setpoint);
  }
  transport_.Drain();
  EXPECT_EQ(responder.stats().setpoints_taken, 1);
  EXPECT_EQ(responder.stats().setpoints_refused, 2);

  SimOptions sim_options;
  sim_options.period_s = Config().period;
  sim_options.duration_s = 2.0;
  SimNode sim(*plant_, transport_, channels_, "lockstep", sim_options);
  EXPECT_EQ(RunLockstep(sim, {}), 400);
  transport_.Drain();

  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.back().setpoints_refused, 2);
  EXPECT_EQ(node->scenario().RawReference(0), 0.005);
  EXPECT_NEAR(plant_->Truth().y, 0.005, 1e-4) << "the load went to the last valid target";
}

// A controller gone non-finite answers nothing more: the fault leaves the handler (nhms-ctrl
// exits 3 with it) before the command is published, and the sim's watchdog takes over.
TEST_F(ResponderOverMemq, ANonFiniteControllerStopsAnswering) {
  ControllerConfig overflowing = Config();
  overflowing.backstepping.gamma_theta = {1e300, 1e300};  // theta_hat overflows in a few periods
  overflowing.estimate_bounds = EstimateBounds{};           // where no box stops it
  const auto node = MakeControlNode("casc", "paper", overflowing);
  ControlResponder responder(transport_, channels_, *node, "casc");
  std::int64_t k = 0;
  try {
    for (; k < 200; ++k) Send(Sensor(k, 1e-3));
    FAIL() << "no RuntimeFault";
  } catch (const RuntimeFault& e) {
    EXPECT_NE(std::string(e.what()).find("went non-finite"), std::string::npos) << e.what();
  }
  ASSERT_GT(k, 0);
  ASSERT_EQ(command_log_.size(), static_cast<std::size_t>(k)) << "no answer to seq " << k;
  EXPECT_EQ(command_log_.back().seq, k - 1);
  EXPECT_EQ(responder.stats().answered, k);
}

TEST_F(ResponderOverMemq, RefusesASimAtAnotherRate) {
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponder responder(transport_, channels_, *node, "pi");
  const sensor_t first = Sensor(0);
  Send(first);
  sim_status_t at_100_hz{};
  at_100_hz.sim_session = first.sim_session;
  at_100_hz.control_period = 0.01;
  transport_.Publish(channels_.sim_status, at_100_hz);
  try {
    transport_.Drain();
    FAIL() << "a sim at 100 Hz and a controller at 200 Hz do not make a loop";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "the sim on TEST_SIM_STATUS runs a control period of 0.01 s but the controller's "
                 "is 0.005 s (control_period): run nhms-sim with --period 0.005");
  }
  EXPECT_EQ(responder.stats().answered, 1);
}

// With the valve bypassed the cascades hold their pressure-loop estimates (BypassInnerLoop): a
// controller not told so would learn from chambers that do not move, and one told so would
// not learn from a real valve.
TEST_F(ResponderOverMemq, RefusesASimWhoseInnerLoopIsNotTheOneItWasToldOf) {
  for (const bool told : {false, true}) {
    const auto node = MakeControlNode("casc", "paper", Config());
    ControlResponderOptions options;
    options.ideal_inner_loop = told;
    ControlResponder responder(transport_, channels_, *node, "casc", options);
    const sensor_t first = Sensor(0);
    Send(first);
    sim_status_t status{};
    status.sim_session = first.sim_session;
    status.control_period = 0.005;
    status.ideal_inner_loop = !told;
    transport_.Publish(channels_.sim_status, status);
    try {
      transport_.Drain();
      FAIL() << "told " << told;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string("the sim on TEST_SIM_STATUS ") + (told ? "drives" : "bypasses") +
                    " the valve but the controller was started " + (told ? "with" : "without") +
                    " --ideal-inner-loop: start both with it or both without");
    }
  }
}

// The sim declares its valve range and stroke in its status (its model's): a controller whose
// config says otherwise would clamp to one u_max while the sim's gate refuses beyond another.
TEST_F(ResponderOverMemq, RefusesASimWhoseModelIsNotItsConfigs) {
  const auto node = MakeControlNode("pi", "setpoint", Config());
  ControlResponderOptions options;
  options.follow_setpoints = true;
  options.config = &Config();
  ControlResponder responder(transport_, channels_, *node, "pi", options);
  const sensor_t first = Sensor(0);
  Send(first);
  sim_status_t status{};
  status.sim_session = first.sim_session;
  status.control_period = 0.005;
  status.u_max = 12;
  status.stroke = 0.05;
  transport_.Publish(channels_.sim_status, status);
  try {
    transport_.Drain();
    FAIL() << "a sim whose valve takes 12 V and a controller that clamps to 10 V";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'nominal_hydraulics.u_max' (10 V) must be the "
                                         "valve's u_max of the sim on TEST_SIM_STATUS (12 V)"),
              std::string::npos)
        << e.what();
  }
  status.u_max = 10;
  status.stroke = 0.03;  // shorter than the config's setpoint range
  ControlResponder second(transport_, ChannelNames("TEST2_"), *node, "pi", options);
  transport_.Publish("TEST2_SENSOR", first);
  transport_.Publish("TEST2_SIM_STATUS", status);
  try {
    transport_.Drain();
    FAIL() << "setpoints up to 48 mm on a stroke of 30 mm";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'setpoint.stroke' (0.05 m) must not exceed the stroke "
                                         "of the sim on TEST2_SIM_STATUS (0.03 m)"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ResponderOverMemq, SetpointsNeedTheSetpointScenario) {
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponderOptions options;
  options.follow_setpoints = true;
  EXPECT_THROW(ControlResponder(transport_, channels_, *node, "pi", options), InputError);
}

}  // namespace
}  // namespace nhms
