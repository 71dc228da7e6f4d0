#include "nhms/experiment/lcm_experiment.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/process/child_process.h"
#include "nhms/experiment/trace_assembler.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/session_id.h"
#include "nhms/transport/subscription.h"

namespace nhms {
namespace {

// Between checks on the children while the run goes.
constexpr auto kPollPeriod = std::chrono::milliseconds(20);
// After the sim has exited: messages still on their way arrive within this quiet time; a busier
// channel (another experiment on it) is given up on after the longest.
constexpr auto kQuietAfterEnd = std::chrono::milliseconds(50);
constexpr auto kLongestDrain = std::chrono::seconds(1);
// Before the children start: the time to hear a live sim on the run's channels (as nhms-sim
// listens before its first sensor message).
constexpr auto kListenForALiveSim = std::chrono::milliseconds(100);

std::string Program(const LcmExperimentOptions& options, const std::string& name) {
  if (options.program_dir.empty()) return ProgramBesideThisOne(name);
  return (std::filesystem::path(options.program_dir) / name).string();
}

std::vector<std::string> CtrlArguments(const std::string& controller,
                                       const LcmExperimentOptions& options) {
  std::vector<std::string> args{"--controller", controller, "--scenario", options.scenario,
                                "--lcm-url", options.lcm_url, "--channel-prefix",
                                options.channel_prefix};
  if (!options.config_path.empty()) args.insert(args.end(), {"--config", options.config_path});
  return args;
}

std::vector<std::string> SimArguments(const LcmExperimentOptions& options) {
  std::vector<std::string> args{"--mode", "lockstep",
                                "--duration", FormatNumber(options.duration_s, 17),
                                "--rate", FormatNumber(1 / options.period_s, 17), "--lcm-url",
                                options.lcm_url, "--channel-prefix", options.channel_prefix};
  if (!options.model_path.empty()) args.insert(args.end(), {"--model", options.model_path});
  if (options.ideal_inner_loop) args.push_back("--ideal-inner-loop");
  return args;
}

// InputError naming the channel and the sim if a sim publishes on `channels` already: a run
// never joins a live pair (docs/interfaces.md, isolation), and starts no child to be refused.
void RequireChannelsOfItsOwn(LcmTransport& transport, const ChannelNames& channels) {
  Subscription<sensor_t> live(transport, channels.sensor);
  transport.HandleUntil([&] { return live.has_message(); }, kListenForALiveSim);
  if (!live.has_message()) return;
  const sensor_t& other = live.latest();
  throw InputError(channels.sensor + ": a sim publishes there already (" +
                   DescribeSession(other.sim_session) +
                   (other.controller_session != 0
                        ? ", paired with the controller " + DescribeSession(other.controller_session)
                        : std::string()) +
                   "): give this run channels of its own (--channel-prefix)");
}

}  // namespace

LcmRun RunLcmExperiment(const std::string& controller, const LcmExperimentOptions& options) {
  const std::int64_t periods = std::llround(options.duration_s / options.period_s);
  if (periods < 1) {
    throw InputError("--duration " + FormatNumber(options.duration_s, 17) +
                     " s is shorter than one control period");
  }
  const std::string ctrl_program = Program(options, "nhms-ctrl");
  const std::string sim_program = Program(options, "nhms-sim");

  // Listening before either child starts, so no message of the run is missed.
  LcmTransport transport(options.lcm_url);
  const ChannelNames channels(options.channel_prefix);
  RequireChannelsOfItsOwn(transport, channels);
  TraceAssembler assembler("lcm");
  LcmRun run;
  Subscription<sensor_t> sensors(transport, channels.sensor, [&](const sensor_t& m) {
    assembler.AddSensor(m, sensors.latest_receive_utime());
    if (options.on_progress) options.on_progress(static_cast<double>(m.seq + 1) / periods);
  });
  Subscription<controller_state_t> states(
      transport, channels.controller_state,
      [&](const controller_state_t& m) { assembler.AddControllerState(m, states.latest_receive_utime()); });
  Subscription<sim_status_t> status(transport, channels.sim_status, [&](const sim_status_t& m) {
    assembler.AddSimStatus(m);
    if (m.finished) run.final_status = m;
  });
  std::unique_ptr<RawSubscription> everything;
  if (options.on_message) {
    everything = std::make_unique<RawSubscription>(transport, channels.prefix + ".*",
                                                   options.on_message);
  }

  const auto interrupted = [&] { return options.stop_requested && options.stop_requested(); };
  // The controller first: it is listening when the sim's first sensor message goes out.
  ChildProcess ctrl("nhms-ctrl (" + controller + ")", ctrl_program, CtrlArguments(controller, options));
  ChildProcess sim("nhms-sim (" + controller + ")", sim_program, SimArguments(options));
  while (!sim.Exited()) {
    transport.HandleFor(kPollPeriod);
    if (interrupted()) {
      sim.Stop(options.stop_grace);
      ctrl.Stop(options.stop_grace);
      throw RuntimeFault("interrupted during the run of " + controller + " over LCM; stopped " +
                         sim.name() + " and " + ctrl.name());
    }
    if (ctrl.Exited() && !ctrl.status()->ok()) {
      sim.Stop(options.stop_grace);
      throw RuntimeFault(ctrl.name() + " died: " + ctrl.status()->Describe());
    }
  }
  if (!sim.status()->ok()) {
    const std::string ctrl_note =
        ctrl.Exited() ? " (" + ctrl.name() + " had exited: " + ctrl.status()->Describe() + ")" : "";
    ctrl.Stop(options.stop_grace);
    throw RuntimeFault(sim.name() + " died: " + sim.status()->Describe() + ctrl_note);
  }
  const auto drain_end = std::chrono::steady_clock::now() + kLongestDrain;
  while (std::chrono::steady_clock::now() < drain_end && transport.HandleFor(kQuietAfterEnd) > 0) {
  }
  const ExitStatus ctrl_end = ctrl.Stop(options.stop_grace);
  if (!ctrl_end.ok()) {
    throw RuntimeFault(ctrl.name() + " did not stop cleanly: " + ctrl_end.Describe());
  }

  std::vector<RunTrace> traces = assembler.Traces();
  const std::size_t recorded = traces.size() == 1 ? traces.front().samples.size() : 0;
  if (traces.size() != 1 || traces.front().controller != controller ||
      recorded != static_cast<std::size_t>(periods)) {
    throw RuntimeFault("the run of " + controller + " over LCM (" + options.lcm_url + ", " +
                       channels.prefix + "*) came back incomplete: " + std::to_string(traces.size()) +
                       " run(s), " + std::to_string(recorded) + " of " + std::to_string(periods) +
                       " periods with both sensor and controller state (another experiment on "
                       "these channels, or messages lost?)");
  }
  run.trace = std::move(traces.front());
  return run;
}

}  // namespace nhms
