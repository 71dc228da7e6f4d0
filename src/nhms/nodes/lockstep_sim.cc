#include "nhms/nodes/lockstep_sim.h"

#include <optional>
#include <string>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"

namespace nhms {
namespace {

// What the gate refused while the sim waited, for the message when it gives up.
std::string RefusedSummary(const CommandCounts& counts) {
  const std::int64_t refused = counts.non_finite + counts.out_of_range + counts.foreign;
  if (refused == 0) return "";
  return " (refused so far: " + std::to_string(counts.non_finite) + " non-finite, " +
         std::to_string(counts.out_of_range) + " out of range, " + std::to_string(counts.foreign) +
         " foreign)";
}

}  // namespace

std::int64_t RunLockstep(SimNode& node, const LockstepOptions& options) {
  if (options.timeout.count() < 1 || options.retries < 0) {
    throw InputError("lockstep: the timeout must be >= 1 ms and the retries >= 0 (got " +
                     std::to_string(options.timeout.count()) + " ms, " +
                     std::to_string(options.retries) + ")");
  }
  std::optional<command_t> answer;
  const CommandHandlerScope handler(node, [&](const command_t& command, CommandVerdict verdict) {
    if (verdict == CommandVerdict::kOnTime) answer = command;
  });

  return node.RunToFinalStatus([&] {
    node.Start();
    node.PublishSensor();
    int repeats = 0;
    while (!node.done() && !node.stop_requested()) {
      node.transport().HandleUntil([&] { return answer.has_value() || node.stop_requested(); },
                                   options.timeout);
      if (answer) {
        const command_t command = *answer;
        answer.reset();
        repeats = 0;
        node.Advance(&command);
        if (!node.done()) node.PublishSensor();
      } else if (!node.stop_requested()) {
        if (repeats == options.retries) {
          throw RuntimeFault("lockstep: no command for seq " + std::to_string(node.seq()) +
                             " at t=" + FormatNumber(node.time()) + " s after " +
                             std::to_string(repeats) + " repeats" +
                             RefusedSummary(node.gate().counts()));
        }
        node.RepeatSensor();
        ++repeats;
      }
    }
  });
}

}  // namespace nhms
