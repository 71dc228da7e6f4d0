// Realtime over memq:// (nodes/realtime_sim.h), at twice the wall clock: the watchdog centres
// the valve while a test controller falls silent or answers garbage, and lets go when it is back.
#include "nhms/nodes/realtime_sim.h"

#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/nodes/sim_node.h"

#include "nodes/loop_over_memq.h"

namespace nhms {
namespace {

using namespace std::chrono_literals;

TEST_F(LoopOverMemq, RealtimeWatchdogCentresTheValveWhileCommandsStopAndLetsGo) {
  ListenToStatus();
  constexpr double kFactor = 2;
  constexpr int kWatchdogMs = 40;
  constexpr int kSilentFrom = 80, kSilentTo = 160, kPeriods = 240;
  const double u_max = plant_->parameters().u_max;
  std::vector<std::int64_t> answered;
  Clock::time_point last_answer_before_silence;
  Clock::time_point trip_seen;
  const Subscription<sim_status_t> trip_watch(
      transport_, channels_.sim_status, [&](const sim_status_t& s) {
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

}  // namespace
}  // namespace nhms
