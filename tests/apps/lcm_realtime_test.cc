// nhms-sim --mode realtime with the real nhms-ctrl over udpm: the sensor rate over 10 s of wall
// time, the watchdog centring the valve when the controller is killed and letting a new one take
// over, and commands that must never reach the valve (not finite, out of range, undecodable, a
// flood of stale ones at 20 times the rate) counted while the loop keeps its 200 Hz. The rig runs
// as a rig should, under SCHED_FIFO where the machine grants it (support/rig_priority.h).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>

#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

#include "support/background_program.h"
#include "support/loopback_route.h"
#include "support/rig_key.h"
#include "support/rig_priority.h"

namespace nhms {
namespace {

using test::AtRigPriority;
using test::BackgroundProgram;
using test::BinPath;
using test::ProgramResult;
using test::UdpmUrl;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr double kRateHz = 200;
constexpr double kUMax = 10;  // V, models/nhms.xml
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// What the test sees of the loop, on its own LCM instance.
class LoopObserver {
 public:
  explicit LoopObserver(const std::string& url)
      : transport_(url),
        sensors_(transport_, channels_.sensor, [this](const sensor_t&) { ++sensor_count_; }),
        commands_(transport_, channels_.command),
        plant_(transport_, channels_.plant_state),
        status_(transport_, channels_.sim_status, [this](const sim_status_t& s) {
          statuses_.push_back({s, status_.latest_receive_utime()});
        }) {
    transport_.SetDropFilter({});
    test::SignAsTheRig(transport_);  // what it sends is a party's of the rig, never a forger's
  }

  // Handles messages until `done` holds; false after `timeout`.
  bool Until(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    return transport_.HandleUntil(done, timeout);
  }
  void For(std::chrono::milliseconds time) {
    const auto end = Clock::now() + time;
    transport_.HandleUntil([&] { return Clock::now() >= end; }, time + 10ms);
  }

  const sim_status_t& status() const { return statuses_.back().status; }
  bool has_status() const { return !statuses_.empty(); }
  struct StampedStatus {
    sim_status_t status;
    std::int64_t receive_utime;  // LCM's wall-clock timestamp at receipt, us
  };
  const std::vector<StampedStatus>& statuses() const { return statuses_; }

  LcmTransport& transport() { return transport_; }
  const ChannelNames& channels() const { return channels_; }
  const Subscription<sensor_t>& sensors() const { return sensors_; }
  const Subscription<command_t>& commands() const { return commands_; }
  const Subscription<plant_state_t>& plant() const { return plant_; }
  std::int64_t sensor_count() const { return sensor_count_; }

 private:
  LcmTransport transport_;
  ChannelNames channels_;
  std::int64_t sensor_count_ = 0;
  Subscription<sensor_t> sensors_;
  Subscription<command_t> commands_;
  Subscription<plant_state_t> plant_;
  Subscription<sim_status_t> status_;
  std::vector<StampedStatus> statuses_;
};

// The pace of the sensor messages on the wall clock: the least-squares slope of their receive
// times (the kernel's, SO_TIMESTAMP) over their seq, so that a stall of the machine, after which
// the sim catches up with its absolute deadlines, moves a few points and not the estimate.
class SensorPace {
 public:
  SensorPace(LcmTransport& transport, const std::string& channel)
      : sensors_(transport, channel, [this](const sensor_t& m) {
          seqs_.push_back(static_cast<double>(m.seq));
          times_s_.push_back(sensors_.latest_receive_utime() * 1e-6);
        }) {}

  double RateHz() const {
    const double n = static_cast<double>(seqs_.size());
    double mean_seq = 0, mean_t = 0;
    for (std::size_t i = 0; i < seqs_.size(); ++i) {
      mean_seq += seqs_[i] / n;
      mean_t += times_s_[i] / n;
    }
    double covariance = 0, variance = 0;
    for (std::size_t i = 0; i < seqs_.size(); ++i) {
      covariance += (seqs_[i] - mean_seq) * (times_s_[i] - mean_t);
      variance += (seqs_[i] - mean_seq) * (seqs_[i] - mean_seq);
    }
    return seqs_.size() > 1 ? variance / covariance : 0.0;
  }
  std::size_t count() const { return seqs_.size(); }

 private:
  std::vector<double> seqs_, times_s_;
  Subscription<sensor_t> sensors_;
};

class RealtimeLoopTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(test::MulticastRoutedThroughLoopback()); }
};

TEST_F(RealtimeLoopTest, HoldsTwoHundredHertzAndTheWatchdogCentresTheValveWhenTheCtrlDies) {
  const std::string url = UdpmUrl(7640);
  // Longer than nhms-sim's default 50 ms, so that a busy machine (the sanitizer build runs this
  // too) does not stall the controller past it while it is alive: beside two compilers this VM
  // stalled even a SCHED_FIFO rig for about 100 ms once in 10 s.
  constexpr int kWatchdogMs = 200;
  LoopObserver loop(url);
  const test::ObserverAtRigPriority observer_priority;
  BackgroundProgram sim(BinPath("nhms-sim"),
                        AtRigPriority({"--mode", "realtime", "--lcm-url", url, "--watchdog-ms",
                                       std::to_string(kWatchdogMs)}));
  auto ctrl = std::make_unique<BackgroundProgram>(
      BinPath("nhms-ctrl"), AtRigPriority({"--controller", "casc-lugre", "--lcm-url", url}));
  ASSERT_TRUE(loop.Until([&] { return loop.has_status() && !loop.status().watchdog_active; }, 5s))
      << "the controller never took over";

  // 10 s of wall time: 2000 periods, within 1 %.
  {
    const SensorPace pace(loop.transport(), loop.channels().sensor);
    loop.For(10s);
    EXPECT_GE(pace.count(), 1980u);
    EXPECT_NEAR(pace.RateHz(), kRateHz, 0.01 * kRateHz);
  }
  EXPECT_NEAR(loop.status().realtime_factor, 1.0, 0.01);
  // A fault of the protocol misses every other answer or all of them; a busy machine some (at
  // SCHED_FIFO beside two compilers on this VM: 10 %, with a kernel that does not preempt).
  EXPECT_LT(loop.status().commands_missing, loop.status().steps / 4)
      << "answers come within the period";
  EXPECT_EQ(loop.status().watchdog_trips, 0);

  // Kill the controller: the valve goes to 0 V once the watchdog's time has passed.
  const std::size_t statuses_before = loop.statuses().size();
  ctrl->Signal(SIGKILL);
  ctrl->Wait(2s);
  ASSERT_TRUE(loop.Until([&] { return loop.status().watchdog_active; }, 2s));
  const LoopObserver::StampedStatus* trip = nullptr;
  for (std::size_t i = statuses_before; i < loop.statuses().size(); ++i) {
    if (loop.statuses()[i].status.watchdog_active) {
      trip = &loop.statuses()[i];
      break;
    }
  }
  ASSERT_NE(trip, nullptr);
  // From the last command to the status that reports the trip, both as this process received
  // them: the watchdog's time, never less, and at most a couple of periods more.
  const double last_command_to_trip_ms =
      (trip->receive_utime - loop.commands().latest_receive_utime()) * 1e-3;
  EXPECT_GE(last_command_to_trip_ms, kWatchdogMs - 1);
  EXPECT_LE(last_command_to_trip_ms, kWatchdogMs + 2 * 1000 / kRateHz + 20);
  EXPECT_EQ(trip->status.u_applied, 0.0);
  EXPECT_EQ(trip->status.watchdog_trips, 1);
  loop.For(300ms);
  EXPECT_TRUE(loop.status().watchdog_active);
  EXPECT_EQ(loop.status().u_applied, 0.0);
  EXPECT_LT(std::fabs(loop.plant().latest().x_v), 1e-3) << "the spool has centred";

  // A new controller takes over again.
  const std::int64_t applied_before = loop.status().commands_applied;
  ctrl = std::make_unique<BackgroundProgram>(
      BinPath("nhms-ctrl"), AtRigPriority({"--controller", "pi", "--lcm-url", url}));
  ASSERT_TRUE(loop.Until([&] { return !loop.status().watchdog_active; }, 5s));
  const sim_status_t at_recovery = loop.status();
  EXPECT_GT(at_recovery.commands_applied, applied_before);
  loop.For(500ms);
  EXPECT_FALSE(loop.status().watchdog_active);
  EXPECT_EQ(loop.status().watchdog_trips, 1);
  // Counted in the sim's own periods: its status comes every 10 periods, so the wall clock's
  // 500 ms show 90 to 100 of them.
  const std::int64_t periods = loop.status().steps - at_recovery.steps;
  EXPECT_GE(periods, 80) << "500 ms at 200 Hz";
  EXPECT_GE(loop.status().commands_applied - at_recovery.commands_applied, periods * 3 / 4)
      << "the new controller answers (nearly) every period";

  sim.Signal(SIGTERM);
  EXPECT_TRUE(sim.Wait(5s).status.ok());
  EXPECT_TRUE(ctrl->Wait(5s).status.ok());
}

// A command for `sensor`'s sim from the controller session `from_session`.
// The threads of a process, by /proc.
std::vector<pid_t> Threads(pid_t pid) {
  std::vector<pid_t> tids;
  std::error_code error;
  for (const auto& task :
       std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task", error)) {
    tids.push_back(static_cast<pid_t>(std::stol(task.path().filename().string())));
  }
  return tids;
}

// --realtime-priority reaches every thread, LCM's udpm receive thread too: left at ordinary
// priority it waits behind ordinary load and the period goes without its command (README, Speed).
TEST_F(RealtimeLoopTest, RealtimePriorityReachesEveryThreadOfSimAndCtrl) {
  const std::string url = UdpmUrl(7784);
  constexpr int kPriority = 10;
  LoopObserver loop(url);
  BackgroundProgram sim(BinPath("nhms-sim"), {"--mode", "realtime", "--lcm-url", url,
                                              "--realtime-priority", std::to_string(kPriority)});
  BackgroundProgram ctrl(BinPath("nhms-ctrl"), {"--controller", "pi", "--lcm-url", url,
                                                "--realtime-priority", std::to_string(kPriority)});
  const bool paired = loop.Until(
      [&] { return sim.Exited() || (loop.has_status() && !loop.status().watchdog_active); }, 10s);
  if (sim.Exited()) {
    const ProgramResult r = sim.Wait(1s);
    if (r.err.find("SCHED_FIFO refused") != std::string::npos) GTEST_SKIP() << r.err;
    FAIL() << r.err;
  }
  ASSERT_TRUE(paired) << "the loop never closed";
  for (BackgroundProgram* program : {&sim, &ctrl}) {
    const std::vector<pid_t> threads = Threads(program->pid());
    EXPECT_GE(threads.size(), 2u) << "main and LCM's receive thread at least";
    for (const pid_t tid : threads) {
      sched_param param{};
      EXPECT_EQ(sched_getscheduler(tid), SCHED_FIFO)
          << "thread " << tid << " of " << program->pid();
      ASSERT_EQ(sched_getparam(tid, &param), 0);
      EXPECT_EQ(param.sched_priority, kPriority) << "thread " << tid;
    }
  }
  sim.Signal(SIGTERM);
  EXPECT_TRUE(sim.Wait(5s).status.ok());
  EXPECT_TRUE(ctrl.Wait(5s).status.ok());
}

command_t Command(const sensor_t& sensor, std::int64_t seq, double u, double p_l,
                  const std::string& from, std::int64_t from_session) {
  command_t c{};
  c.seq = seq;
  c.utime = seq * 5000;
  c.u = u;
  c.p_l_desired = p_l;
  c.controller = from;
  c.controller_session = from_session;
  c.sim_session = sensor.sim_session;
  return c;
}

TEST_F(RealtimeLoopTest, BadCommandsAndAFloodNeverReachTheValve) {
  const std::string url = UdpmUrl(7641);
  LoopObserver loop(url);
  const test::ObserverAtRigPriority observer_priority;
  BackgroundProgram sim(BinPath("nhms-sim"),
                        AtRigPriority({"--mode", "realtime", "--lcm-url", url}));
  ASSERT_TRUE(loop.Until([&] { return loop.sensors().has_message() && loop.has_status(); }, 5s));

  // No controller yet: commands for the newest sensor message, each one unfit for the valve.
  const std::string& channel = loop.channels().command;
  const auto newest = [&] { return loop.sensors().latest().seq; };
  constexpr std::int64_t kFaulty = 0xfa;  // the test's controller session
  const auto faulty = [&](double u, double p_l) {
    return Command(loop.sensors().latest(), newest(), u, p_l, "faulty", kFaulty);
  };
  for (const auto& [u, p_l] : std::vector<std::pair<double, double>>{
           {kNaN, 0}, {kInf, 0}, {-kInf, 0}, {1.0, kNaN}, {1.0, -kInf}}) {
    loop.transport().Publish(channel, faulty(u, p_l));
  }
  for (double u : {10.5, -11.0, 1e6}) loop.transport().Publish(channel, faulty(u, 0));
  const command_t valid = Command(loop.sensors().latest(), 0, 1.0, 0, "faulty", kFaulty);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(valid.getEncodedSize()));
  valid.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  loop.transport().PublishBytes(channel, bytes.data(), static_cast<int>(bytes.size()) - 3);  // cut
  bytes.push_back(0);
  loop.transport().PublishBytes(channel, bytes.data(), static_cast<int>(bytes.size()));  // extra
  loop.transport().Publish(channel, loop.sensors().latest());  // another type
  const std::uint8_t noise[] = {0xde, 0xad, 0xbe, 0xef};
  loop.transport().PublishBytes(channel, noise, sizeof noise);
  loop.For(300ms);  // several statuses later
  {
    const sim_status_t& s = loop.status();
    EXPECT_EQ(s.commands_non_finite, 5);
    EXPECT_EQ(s.commands_out_of_range, 3);
    EXPECT_EQ(s.commands_undecodable, 4);
    EXPECT_EQ(s.commands_applied, 0);
    EXPECT_TRUE(s.watchdog_active) << "refused commands do not count as commands";
    EXPECT_EQ(s.watchdog_trips, 0);
    for (const auto& stamped : loop.statuses()) EXPECT_EQ(stamped.status.u_applied, 0.0);
  }

  // A controller, then a flood of stale commands at 20 times the rate for 3 s.
  BackgroundProgram ctrl(BinPath("nhms-ctrl"),
                         AtRigPriority({"--controller", "pi", "--lcm-url", url}));
  ASSERT_TRUE(loop.Until([&] { return !loop.status().watchdog_active; }, 5s));
  loop.For(200ms);
  const sim_status_t before = loop.status();
  constexpr double kFloodU = 9.5;  // in range, and no pi command here comes near it
  std::int64_t flooded = 0;
  const SensorPace pace(loop.transport(), loop.channels().sensor);
  const auto interval = std::chrono::microseconds(static_cast<int>(1e6 / (20 * kRateHz)));
  const auto flood_end = Clock::now() + 3s;
  for (auto next = Clock::now(); next < flood_end; next += interval) {
    // Two and three periods old: never valid, whatever the sim has published meanwhile. In the
    // name of the sim's partner, so that only their age refuses them.
    const sensor_t& sensor = loop.sensors().latest();
    const std::int64_t seq = newest() - 2 - (flooded % 2);
    loop.transport().Publish(channel,
                             Command(sensor, seq, kFloodU, 0, "flood", sensor.controller_session));
    ++flooded;
    std::this_thread::sleep_until(next + interval);
    loop.transport().Drain();
  }
  const double rate = pace.RateHz();
  loop.For(200ms);
  const sim_status_t after = loop.status();

  EXPECT_NEAR(flooded, 3 * 20 * kRateHz, 0.05 * 3 * 20 * kRateHz);
  EXPECT_NEAR(rate, kRateHz, 0.01 * kRateHz) << "the loop kept its rate through the flood";
  const std::int64_t refused = (after.commands_stale - before.commands_stale) +
                               (after.commands_out_of_order - before.commands_out_of_order);
  EXPECT_GE(refused, flooded * 99 / 100);
  // Beyond the flood, only the controller's own answers that came too late.
  EXPECT_LE(refused, flooded + (after.commands_missing - before.commands_missing) + 10);
  const std::int64_t periods = after.steps - before.steps;
  EXPECT_GE(periods, 600);
  // Every process on the URL receives the flood (udpm filters channels after receipt), the
  // controller too: on a busy machine an answer may now and then miss its period.
  EXPECT_GE(after.commands_applied - before.commands_applied, periods * 3 / 4)
      << "the controller's answers still got through";
  EXPECT_LE(after.commands_missing - before.commands_missing, periods / 4);
  EXPECT_FALSE(after.watchdog_active);
  for (const auto& stamped : loop.statuses()) {
    EXPECT_NE(stamped.status.u_applied, kFloodU) << "a flood command reached the valve";
    EXPECT_LE(std::fabs(stamped.status.u_applied), kUMax);
  }

  sim.Signal(SIGTERM);
  const ProgramResult s = sim.Wait(5s);
  EXPECT_TRUE(s.status.ok()) << s.err;
  EXPECT_TRUE(ctrl.Wait(5s).status.ok());
}

}  // namespace
}  // namespace nhms
