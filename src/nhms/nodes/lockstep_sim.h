#pragma once
// Lockstep (docs/interfaces.md): the sim publishes sensor k, waits for the command that echoes k,
// holds it over [t_k, t_k+1), steps and publishes sensor k+1. Simulated time runs as fast as the
// two processes answer each other, and a run is deterministic: the same numbers as in process. A
// lost message is recovered: after `timeout` without the answer the sim publishes sensor k again;
// after `retries` repeats in a row it gives up. A command refused by the gate (not finite, out of
// range, foreign, a repeat) is no answer, like a lost packet.

#include <chrono>

#include "nhms/nodes/sim_node.h"

namespace nhms {

struct LockstepOptions {
  std::chrono::milliseconds timeout{10};  // wait for the answer before repeating sensor k
  int retries = 500;                      // repeats of one sensor message before giving up
};

// Runs `node` from Start() until its duration is simulated or a stop is requested, publishing the
// final status (finished) either way. Returns the periods simulated. When the controller is silent
// through all retries: publishes the final status, then throws RuntimeFault
// "lockstep: no command for seq k at t=... s after N repeats".
std::int64_t RunLockstep(SimNode& node, const LockstepOptions& options);

}  // namespace nhms
