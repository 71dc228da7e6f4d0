#include "nhms/experiment/lcm_experiment.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/whole_steps.h"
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
// listens before its first sensor message, meanwhile: it starts after this listening has).
constexpr auto kListenForALiveSim = std::chrono::milliseconds(100);
constexpr char kSimName[] = "nhms-sim: ";  // how nhms-sim's one-line messages begin

// What nhms-sim said, if it was a refusal of bad input: exit 2 and one line "nhms-sim: ...",
// returned without the program's name and the newline, to become this run's own line.
std::optional<std::string> OneLineRefusal(const ChildProcess& sim, const std::string& said) {
  const ExitStatus& status = *sim.status();
  const std::size_t prefix = std::strlen(kSimName);
  if (status.signaled || status.code != kExitBadInput || said.rfind(kSimName, 0) != 0 ||
      said.find('\n') + 1 != said.size()) {
    return std::nullopt;
  }
  return said.substr(prefix, said.size() - prefix - 1);
}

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
  if (options.ideal_inner_loop) args.push_back("--ideal-inner-loop");
  return args;
}

std::vector<std::string> SimArguments(const LcmExperimentOptions& options) {
  std::vector<std::string> args{"--mode", "lockstep",
                                "--duration", FormatNumber(options.duration_s, 17),
                                "--period", FormatNumber(options.period_s, 17), "--lcm-url",
                                options.lcm_url, "--channel-prefix", options.channel_prefix};
  if (!options.model_path.empty()) args.insert(args.end(), {"--model", options.model_path});
  if (options.ideal_inner_loop) args.push_back("--ideal-inner-loop");
  // An outside controller has no scenario of its own: the sim owns it (one owner per run).
  if (!options.controller_command.empty()) {
    args.insert(args.end(), {"--scenario", options.scenario});
    if (!options.config_path.empty()) args.insert(args.end(), {"--config", options.config_path});
  }
  return args;
}

// The controller process: nhms-ctrl, or the outside program told where to meet the sim.
std::unique_ptr<ChildProcess> StartController(const std::string& controller,
                                              const LcmExperimentOptions& options) {
  if (options.controller_command.empty()) {
    return std::make_unique<ChildProcess>("nhms-ctrl (" + controller + ")",
                                          Program(options, "nhms-ctrl"),
                                          CtrlArguments(controller, options));
  }
  const std::string& program = options.controller_command.front();
  return std::make_unique<ChildProcess>(
      "the controller command (" + program + ")", program,
      std::vector<std::string>(options.controller_command.begin() + 1,
                               options.controller_command.end()),
      std::vector<std::string>{"LCM_DEFAULT_URL=" + options.lcm_url,
                               "NHMS_CHANNEL_PREFIX=" + options.channel_prefix});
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
  bool none() const { return count_ == 0; }

 private:
  std::vector<bool> seen_;
  std::int64_t count_ = 0;
};

// InputError naming the channel and the sim if a sim other than the run's own (process own_sim)
// publishes on `channels` already: a run never joins a live pair (docs/interfaces.md,
// isolation). The run's sim loads its model meanwhile; its output is captured, so the refusal is
// one line, this process's.
void RequireChannelsOfItsOwn(LcmTransport& transport, const ChannelNames& channels,
                             pid_t own_sim) {
  std::optional<sensor_t> other;
  Subscription<sensor_t> live(transport, channels.sensor, [&](const sensor_t& m) {
    if (!other && ProcessOfSession(m.sim_session) != own_sim) other = m;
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

void CheckRunsInTheSim(const std::vector<std::string>& controllers,
                       const LcmExperimentOptions& options) {
  std::vector<std::string> args{"--check", "--scenario", options.scenario};
  if (!options.model_path.empty()) args.insert(args.end(), {"--model", options.model_path});
  if (!options.config_path.empty()) args.insert(args.end(), {"--config", options.config_path});
  for (const std::string& name : controllers) args.insert(args.end(), {"--controller", name});
  ChildProcess check("nhms-sim --check", Program(options, "nhms-sim"), args, {},
                     ChildOutput::kCaptured);
  const std::string said = check.ReadOutputToEnd();
  if (check.status()->ok()) return;
  if (const auto refusal = OneLineRefusal(check, said)) throw InputError(*refusal);
  throw RuntimeFault(check.name() + " failed (" + check.status()->Describe() + "): " + said);
}

LcmRun RunLcmExperiment(const std::string& controller, const LcmExperimentOptions& options) {
  const std::int64_t periods =
      RequirePeriodsIn("--duration", options.duration_s, options.period_s, "the run's period");
  const bool outside = !options.controller_command.empty();
  if (!outside) Program(options, "nhms-ctrl");  // InputError before anything starts
  const std::string sim_program = Program(options, "nhms-sim");

  // Listening before either child starts, so no message of the run is missed.
  LcmTransport transport(options.lcm_url);
  const ChannelNames channels(options.channel_prefix);
  TraceAssembler assembler("lcm");
  LcmRun run;
  SeqTally sensor_seqs(periods);
  SeqTally state_seqs(periods);
  SeqTally command_seqs(periods);  // an outside controller may publish no state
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
  // nhms-ctrl's controller state holds its reference and command; an outside controller's trace
  // is its commands with the sim's references. What the trace does not need is not subscribed,
  // so the kernel drops it before this process wakes (channel_filter.h).
  std::unique_ptr<Subscription<command_t>> commands;
  std::unique_ptr<Subscription<reference_t>> references;
  if (outside) {
    commands = std::make_unique<Subscription<command_t>>(
        transport, channels.command, [&](const command_t& m) {
          assembler.AddCommand(m, commands->latest_receive_utime());
          command_seqs.Add(m.seq);
        });
    references = std::make_unique<Subscription<reference_t>>(
        transport, channels.reference, [&](const reference_t& m) { assembler.AddReference(m); });
  }
  Subscription<sim_status_t> status(transport, channels.sim_status, [&](const sim_status_t& m) {
    assembler.AddSimStatus(m);
    if (m.finished) run.final_status = m;
  });
  std::unique_ptr<RawSubscription> everything;
  if (options.on_message) {
    everything = std::make_unique<RawSubscription>(transport, channels.prefix + ".*",
                                                   options.on_message);
  }
  const auto whole = [&] {
    return run.final_status && sensor_seqs.whole() &&
           (outside ? command_seqs.whole() : state_seqs.whole());
  };

  const auto interrupted = [&] { return options.stop_requested && options.stop_requested(); };
  // The sim first: it loads its model and listens for another sim (publishing nothing) while
  // this process listens too and then starts the controller, so the controller is there for its
  // first sensor message (else lockstep repeats it; an outside controller may take longer).
  const std::string sim_name = "nhms-sim (" + (outside ? options.controller_command.front()
                                                        : controller) + ")";
  ChildProcess sim(sim_name, sim_program, SimArguments(options), {}, ChildOutput::kCaptured);
  const auto relay_sim_output = [&] { std::fputs(sim.ReadAvailableOutput().c_str(), stderr); };
  // Once the sim is stopped: what it said on its way out.
  const auto relay_sim_last_words = [&] { std::fputs(sim.ReadOutputToEnd().c_str(), stderr); };
  try {
    RequireChannelsOfItsOwn(transport, channels, sim.pid());
  } catch (const InputError&) {
    sim.Stop(std::chrono::milliseconds(0));  // still listening: gone before it publishes
    throw;
  }
  const std::unique_ptr<ChildProcess> ctrl_process = StartController(controller, options);
  ChildProcess& ctrl = *ctrl_process;
  const std::string run_name = outside ? ctrl.name() : controller;
  // Asleep between the children's exits and kPollPeriod; the messages queued meanwhile are
  // handled in one go, so this process wakes ~50 times a second, not at every message.
  while (!sim.Exited()) {
    ChildProcess::WaitForAny(ctrl.Exited() ? std::vector<ChildProcess*>{&sim}
                                           : std::vector<ChildProcess*>{&sim, &ctrl},
                             kPollPeriod);
    transport.Drain();
    relay_sim_output();
    if (interrupted()) {
      sim.Stop(options.stop_grace);
      ctrl.Stop(options.stop_grace);
      relay_sim_last_words();
      throw RuntimeFault("interrupted during the run of " + run_name + " over LCM; stopped " +
                         sim.name() + " and " + ctrl.name());
    }
    if (ctrl.Exited() && !ctrl.status()->ok()) {
      sim.Stop(options.stop_grace);
      relay_sim_last_words();
      throw RuntimeFault(ctrl.name() + " died: " + ctrl.status()->Describe());
    }
  }
  std::string said = sim.ReadOutputToEnd();
  if (!sim.status()->ok()) {
    const std::string ctrl_note =
        ctrl.Exited() ? " (" + ctrl.name() + " had exited: " + ctrl.status()->Describe() + ")" : "";
    ctrl.Stop(options.stop_grace);
    // Refused before its first period (e.g. another sim heard after this process listened): its
    // one line is this run's.
    if (const auto refusal = OneLineRefusal(sim, said); refusal && sensor_seqs.none()) {
      throw InputError(*refusal);
    }
    std::fputs(said.c_str(), stderr);
    throw RuntimeFault(sim.name() + " died: " + sim.status()->Describe() + ctrl_note);
  }
  std::fputs(said.c_str(), stderr);
  // The controller leaves on the sim's final status, having published all it will.
  ctrl.WaitFor(kQuietAfterEnd);
  transport.Drain();
  // Without a log, a whole trace needs nothing more; a log takes every message still on its way.
  const auto drain_end = std::chrono::steady_clock::now() + kLongestDrain;
  while ((options.on_message || !whole()) && std::chrono::steady_clock::now() < drain_end &&
         transport.HandleFor(kQuietAfterEnd) > 0) {
  }
  // nhms-ctrl leaves by itself on the sim's final status; an outside program may wait for SIGTERM.
  const bool exited_by_itself = ctrl.Exited();
  const ExitStatus ctrl_end = ctrl.Stop(options.stop_grace);
  if (!ctrl_end.ok() && (exited_by_itself || !outside)) {
    throw RuntimeFault(ctrl.name() + " did not stop cleanly: " + ctrl_end.Describe());
  }

  std::vector<RunTrace> traces = assembler.Traces();
  const std::size_t recorded = traces.size() == 1 ? traces.front().samples.size() : 0;
  if (traces.size() != 1 || (!outside && traces.front().controller != controller) ||
      recorded != static_cast<std::size_t>(periods)) {
    throw RuntimeFault("the run of " + run_name + " over LCM (" + options.lcm_url + ", " +
                       channels.prefix + "*) came back incomplete: " + std::to_string(traces.size()) +
                       " run(s), " + std::to_string(recorded) + " of " + std::to_string(periods) +
                       " periods with both sensor and controller state (another experiment on "
                       "these channels, or messages lost?)");
  }
  run.trace = std::move(traces.front());
  if (outside && !controller.empty()) run.trace.controller = controller;
  if (run.trace.controller.empty()) {
    run.trace.controller = std::filesystem::path(options.controller_command.front()).filename();
  }
  return run;
}

}  // namespace nhms
