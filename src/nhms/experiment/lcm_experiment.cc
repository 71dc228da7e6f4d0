#include "nhms/experiment/lcm_experiment.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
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

// Between checks on the children while the run goes, and between handlings of the messages.
constexpr auto kPollPeriod = std::chrono::milliseconds(20);
// After the sim has exited: messages still on their way arrive within this quiet time; a busier
// channel (another experiment on it) is given up on after the longest.
constexpr auto kQuietAfterEnd = std::chrono::milliseconds(50);
constexpr auto kLongestDrain = std::chrono::seconds(1);
// Before the controller starts: the time to hear a live sim on the run's channels (as nhms-sim
// listens before its first sensor message, meanwhile).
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

// Counts the distinct seqs 0 .. periods-1 of one stream: the run's trace is whole when both
// streams have them all.
class SeqTally {
 public:
  explicit SeqTally(std::int64_t periods) : seen_(static_cast<std::size_t>(periods), false) {}
  void Add(std::int64_t seq) {
    const auto at = static_cast<std::size_t>(seq);
    if (seq < 0 || at >= seen_.size() || seen_[at]) return;
    seen_[at] = true;
    ++count_;
  }
  bool whole() const { return count_ == static_cast<std::int64_t>(seen_.size()); }

 private:
  std::vector<bool> seen_;
  std::int64_t count_ = 0;
};

// InputError naming the channel and the sim if a sim other than `own_sim` (our child, silent
// while it listens itself) publishes on `channels`: a run never joins a live pair
// (docs/interfaces.md, isolation), and starts no controller to be refused.
void RequireChannelsOfItsOwn(LcmTransport& transport, const ChannelNames& channels,
                             pid_t own_sim) {
  std::optional<sensor_t> other;
  Subscription<sensor_t> live(transport, channels.sensor, [&](const sensor_t& m) {
    const auto pid = static_cast<std::uint64_t>(m.sim_session) >> 32;  // session_id.h
    if (!other && pid != static_cast<std::uint64_t>(own_sim)) other = m;
  });
  transport.HandleUntil([&] { return other.has_value(); }, kListenForALiveSim);
  if (!other) return;
  throw InputError(channels.sensor + ": a sim publishes there already (" +
                   DescribeSession(other->sim_session) +
                   (other->controller_session != 0
                        ? ", paired with the controller " + DescribeSession(other->controller_session)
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
  TraceAssembler assembler("lcm");
  LcmRun run;
  SeqTally sensor_seqs(periods);
  SeqTally state_seqs(periods);
  Subscription<sensor_t> sensors(transport, channels.sensor, [&](const sensor_t& m) {
    assembler.AddSensor(m, sensors.latest_receive_utime());
    sensor_seqs.Add(m.seq);
    if (options.on_progress) options.on_progress(static_cast<double>(m.seq + 1) / periods);
  });
  Subscription<controller_state_t> states(
      transport, channels.controller_state, [&](const controller_state_t& m) {
        assembler.AddControllerState(m, states.latest_receive_utime());
        state_seqs.Add(m.seq);
      });
  Subscription<sim_status_t> status(transport, channels.sim_status, [&](const sim_status_t& m) {
    assembler.AddSimStatus(m);
    if (m.finished) run.final_status = m;
  });
  std::unique_ptr<RawSubscription> everything;
  if (options.on_message) {
    everything = std::make_unique<RawSubscription>(transport, channels.prefix + ".*",
                                                   options.on_message);
  }
  const auto whole = [&] { return run.final_status && sensor_seqs.whole() && state_seqs.whole(); };

  const auto interrupted = [&] { return options.stop_requested && options.stop_requested(); };
  // The sim first: it loads its model and listens for another sim (publishing nothing) while
  // this process listens too; then the controller, which starts in less time than the sim's
  // listening has left, so it is there for the first sensor message (else lockstep repeats it).
  ChildProcess sim("nhms-sim (" + controller + ")", sim_program, SimArguments(options));
  RequireChannelsOfItsOwn(transport, channels, sim.pid());
  ChildProcess ctrl("nhms-ctrl (" + controller + ")", ctrl_program, CtrlArguments(controller, options));
  // Asleep between the children's exits and kPollPeriod; the messages queued meanwhile are
  // handled in one go, so this process wakes ~50 times a second, not at every message.
  while (!sim.Exited()) {
    ChildProcess::WaitForAny(ctrl.Exited() ? std::vector<ChildProcess*>{&sim}
                                           : std::vector<ChildProcess*>{&sim, &ctrl},
                             kPollPeriod);
    transport.Drain();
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
  // The controller leaves on the sim's final status, having published all it will.
  ctrl.WaitFor(kQuietAfterEnd);
  transport.Drain();
  // Without a log, a whole trace needs nothing more; a log takes every message still on its way.
  const auto drain_end = std::chrono::steady_clock::now() + kLongestDrain;
  while ((options.on_message || !whole()) && std::chrono::steady_clock::now() < drain_end &&
         transport.HandleFor(kQuietAfterEnd) > 0) {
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
