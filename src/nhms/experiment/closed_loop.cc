#include "nhms/experiment/closed_loop.h"

#include <chrono>
#include <cmath>

namespace nhms {

RunTrace RunClosedLoop(Plant& plant, ControlNode& node, const ClosedLoopOptions& options) {
  const double period = node.period();
  const long steps = std::lround(options.duration_s / period);
  RunTrace trace;
  trace.controller = node.controller().name();
  trace.transport = "inproc";
  trace.ideal_inner_loop = options.ideal_inner_loop;
  trace.u_max = plant.parameters().u_max;
  trace.samples.reserve(static_cast<std::size_t>(steps));

  plant.Reset();
  node.Reset();
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    const SensorSample sensor = plant.Sense();
    const ControlOutput out = node.Step(sensor);
    trace.samples.push_back({sensor, node.state()});
    if (options.on_step) options.on_step({k, sensor, plant.Truth(), out, node.state()});
    if (options.ideal_inner_loop) {
      plant.AdvanceLoadPressure(out.p_l_desired, period);
    } else {
      plant.AdvanceVoltage(out.u, period);
    }
    if (options.on_progress) options.on_progress(static_cast<double>(k + 1) / steps);
  }
  trace.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return trace;
}

}  // namespace nhms
