#include "nhms/nodes/realtime_sim.h"

#include <cmath>
#include <optional>
#include <string>

#include "nhms/core/errors.h"
#include "nhms/nodes/deadline_clock.h"

namespace nhms {
namespace {

using Clock = DeadlineClock::Clock;

// LCM waits in whole milliseconds: wait with it while at least this much is left, then sleep to
// the deadline exactly and take what came meanwhile.
constexpr auto kSleepMargin = std::chrono::milliseconds(2);

}  // namespace

std::int64_t RunRealtime(SimNode& node, const RealtimeOptions& options) {
  if (!(std::isfinite(options.realtime_factor) && options.realtime_factor > 0)) {
    throw InputError("realtime factor must be finite and > 0 (got " +
                     std::to_string(options.realtime_factor) + ")");
  }
  if (options.watchdog.count() < 1) {
    throw InputError("watchdog must be >= 1 ms (got " + std::to_string(options.watchdog.count()) +
                     " ms)");
  }

  std::optional<command_t> held;  // the newest command taken
  Clock::time_point taken_at;     // when it was taken
  bool answered = false;          // the answer to the sensor message now out has been taken
  const CommandHandlerScope handler(node, [&](const command_t& command, CommandVerdict verdict) {
    if (!IsTaken(verdict)) return;
    held = command;
    taken_at = Clock::now();
    answered = answered || verdict == CommandVerdict::kOnTime;
  });

  ProtocolCounts counts;
  // Simulates the period now running with the held command, or 0 V under the watchdog; a change
  // of the watchdog's state is published at once.
  const auto advance = [&] {
    const bool silent = !held || Clock::now() - taken_at > options.watchdog;
    const bool changes = silent != counts.watchdog_active;
    if (changes && silent) ++counts.watchdog_trips;
    counts.watchdog_active = silent;
    node.Advance(silent ? nullptr : &*held);
    if (changes) node.PublishStatus();
  };

  return node.RunToFinalStatus([&] {
    counts.watchdog_active = true;  // no command yet
    node.Start(&counts);
    const DeadlineClock clock(node.options().period_s / options.realtime_factor, Clock::now());
    node.PublishSensor();
    while (!node.done() && !node.stop_requested()) {
      const Clock::time_point deadline = clock.deadline(node.seq() + 1);
      bool simulated = false;
      for (;;) {
        if (answered && !simulated) {
          advance();
          simulated = true;
        }
        const auto remaining = deadline - Clock::now();
        if (node.stop_requested() || remaining <= Clock::duration::zero()) break;
        if (remaining < kSleepMargin) {
          DeadlineClock::SleepUntil(deadline);
          break;
        }
        node.transport().HandleFor(
            std::chrono::floor<std::chrono::milliseconds>(remaining - kSleepMargin / 2));
      }
      if (node.stop_requested()) break;
      node.transport().Drain();
      if (!simulated) {
        if (!answered) ++counts.commands_missing;
        advance();
      }
      answered = false;
      if (!node.done()) node.PublishSensor();
    }
  });
}

}  // namespace nhms
