#include "nhms/experiment/closed_loop.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "nhms/experiment/trace_assembler.h"
#include "nhms/nodes/control_responder.h"
#include "nhms/nodes/lockstep_sim.h"
#include "nhms/nodes/sim_node.h"
#include "nhms/transport/in_process_transport.h"
#include "nhms/transport/subscription.h"

namespace nhms {

RunTrace RunClosedLoop(Plant& plant, ControlNode& node, const ClosedLoopOptions& options) {
  const ChannelNames& channels = options.channels;
  InProcessTransport transport;

  SimOptions sim_options;
  sim_options.period_s = node.period();
  sim_options.duration_s = options.duration_s;
  sim_options.ideal_inner_loop = options.ideal_inner_loop;
  SimNode sim(plant, transport, channels, "lockstep", sim_options);

  ControlResponderOptions responder_options;
  responder_options.duration_s = options.duration_s;
  responder_options.ideal_inner_loop = options.ideal_inner_loop;
  node.Reset();
  ControlResponder responder(transport, channels, node, node.controller().name(),
                             responder_options);

  const double periods = std::round(options.duration_s / node.period());
  TraceAssembler assembler("inproc");
  Subscription<sensor_t> sensors(transport, channels.sensor,
                                 [&](const sensor_t& m) { assembler.AddSensor(m); });
  Subscription<controller_state_t> states(transport, channels.controller_state,
                                          [&](const controller_state_t& m) {
                                            assembler.AddControllerState(m);
                                            if (options.on_progress)
                                              options.on_progress((m.seq + 1) / periods);
                                          });
  Subscription<sim_status_t> statuses(transport, channels.sim_status,
                                      [&](const sim_status_t& m) { assembler.AddSimStatus(m); });
  std::unique_ptr<RawSubscription> everything;
  if (options.on_message) {
    everything = std::make_unique<RawSubscription>(
        transport, channels.prefix + ".*",
        [&](const RawMessage& m) { options.on_message(m, sim.time()); });
  }

  const auto start = std::chrono::steady_clock::now();
  RunLockstep(sim, LockstepOptions{});
  transport.Drain();  // the final status
  const double wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<RunTrace> traces = assembler.Traces();
  RunTrace trace = std::move(traces.front());
  trace.wall_time_s = wall_time_s;
  return trace;
}

}  // namespace nhms
