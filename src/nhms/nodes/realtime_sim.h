#pragma once
// Realtime (docs/interfaces.md): the sim paces itself on the wall clock, publishing sensor k at the
// absolute deadline start + k T / factor, and holds the newest command taken. Period k is simulated
// as soon as its answer arrives (so sensor k+1 is ready at its deadline), else at the deadline with
// the command held (counted missing). A watchdog holds the valve at 0 V (spool centred) while no
// command has been taken for `watchdog` of wall time, reports it in the status at once, counts the
// trip, and lets go when commands come back. Until the first command the valve is at 0 V too.

#include <chrono>

#include "nhms/nodes/sim_node.h"

namespace nhms {

struct RealtimeOptions {
  double realtime_factor = 1;  // simulated s per wall-clock s
  // Wall time without a command taken: valve to 0 V; the takeover time is the same flag.
  std::chrono::milliseconds watchdog = SimOptions{}.takeover_after;
};

// Runs `node` from Start() until its duration is simulated or a stop is requested; publishes the
// final status (finished). Returns the periods simulated. InputError for a factor that is not
// finite and > 0 or a watchdog under 1 ms.
std::int64_t RunRealtime(SimNode& node, const RealtimeOptions& options);

}  // namespace nhms
