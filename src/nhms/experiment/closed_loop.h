#pragma once
// The in-process closed loop: the LCM loop's two ends in one process, on a transport of its own
// (per run, so runs in threads never meet). The plant end is a SimNode run in lockstep, the
// controller end a ControlResponder around the ControlNode: the same protocol, counters and
// messages as nhms-sim and nhms-ctrl over LCM, and the trace assembled from the messages as the
// LCM run's is (TraceAssembler), so the two are the same bit for bit.

#include <functional>

#include "nhms/experiment/trace.h"
#include "nhms/nodes/control_node.h"
#include "nhms/plant/plant.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/raw_subscription.h"

namespace nhms {

struct ClosedLoopOptions {
  double duration_s = 0;          // whole control periods are run: [0, duration)
  bool ideal_inner_loop = false;  // the plant takes p_Ld directly (valve and chambers bypassed)
  ChannelNames channels;          // the loop's channels (what a log of it names)
  // Called after each sample with the fraction done, e.g. for a progress bar.
  std::function<void(double fraction)> on_progress;
  // Every message of the loop, in the order the two ends publish them, with the simulated time
  // they went out at (s): that of their period's sensor message, the final status's at the end.
  std::function<void(const RawMessage&, double t_s)> on_message;
};

// Resets both, runs, and returns the trace (transport "inproc"). Throws RuntimeFault when the plant
// diverges or the controller's command or state goes non-finite (ControlNode::Step), InputError
// when the period is not a whole number of the plant's timesteps (SimNode).
RunTrace RunClosedLoop(Plant& plant, ControlNode& node, const ClosedLoopOptions& options);

}  // namespace nhms
