#pragma once
// The in-process closed loop: plant and control node in one process, the command held over each
// control period (zero-order hold), exactly the protocol the two processes follow in lockstep.

#include <functional>

#include "nhms/nodes/control_node.h"
#include "nhms/experiment/trace.h"
#include "nhms/plant/plant.h"

namespace nhms {

// One control period as the plant and controller processes would publish it, for recording.
struct ClosedLoopStep {
  long k;                             // sample index: the messages' seq
  const SensorSample& sensor;         // measured at t_k
  const PlantState& plant;            // the truth at t_k
  const ControlOutput& output;        // the command held over [t_k, t_k+1)
  const ControllerState& controller;  // after the update at t_k
};

struct ClosedLoopOptions {
  double duration_s = 0;          // whole control periods are run: [0, duration)
  bool ideal_inner_loop = false;  // the plant takes p_Ld directly (valve and chambers bypassed)
  // Called after each sample with the fraction done, e.g. for a progress bar.
  std::function<void(double fraction)> on_progress;
  // Called once per period with a finite command, before the plant advances (e.g. to log it).
  std::function<void(const ClosedLoopStep&)> on_step;
};

// Resets both, runs, and returns the trace. Throws RuntimeFault when the plant diverges or the
// controller's command or state goes non-finite (ControlNode::Step, before the plant takes it).
RunTrace RunClosedLoop(Plant& plant, ControlNode& node, const ClosedLoopOptions& options);

}  // namespace nhms
