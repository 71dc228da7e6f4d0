#include "nhms/experiment/lcm_experiment.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "nhms/core/diagnostic.h"
#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/whole_steps.h"
#include "nhms/experiment/trace_assembler.h"
#include "nhms/nodes/live_sim.h"
#include "nhms/process/child_process.h"
#include "nhms/transport/key_options.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/message_key.h"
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
// nhms-run's children say why they ended as a value (core/diagnostic.h), not as prose to parse.
const std::string kStructuredDiagnostics = std::string(kDiagnosticsVariable) + "=line";

// The child's refusal of bad input, if that is how it ended: exit 2 and its diagnostic said so.
std::optional<std::string> Refusal(const ChildProcess& child, const DiagnosticReader& said) {
  const ExitStatus& status = *child.status();
  if (status.signaled || status.code != kExitBadInput || !said.diagnostic() ||
      said.diagnostic()->code != kExitBadInput) {
    return std::nullopt;
  }
  return said.diagnostic()->message;
}

// Relays a child's last diagnostic as a person reads it ("nhms-sim: ..."), when it is not
// this run's own refusal.
void RelayDiagnostic(const DiagnosticReader& said) {
  if (said.diagnostic()) std::fprintf(stderr, "%s\n", said.diagnostic()->Text().c_str());
}

// --set KEY=VALUE for each override: the children read the config the parent checked.
void AddOverrides(const LcmExperimentOptions& options, std::vector<std::string>* args) {
  for (const std::string& o : options.config_overrides) args->insert(args->end(), {"--set", o});
}

std::string Program(const LcmExperimentOptions& options, const std::string& name) {
  if (options.program_dir.empty()) return ProgramBesideThisOne(name);
  return (std::filesystem::path(options.program_dir) / name).string();
}

// The run's key for one child: the read end of a pipe that holds it, which the child inherits as
// kKeyDescriptor (never on the wire, in a file or in an argument; a pipe's contents are readable
// by its holders only). Insecure: none.
class KeyPipe {
 public:
  explicit KeyPipe(const std::optional<MessageKey>& key) {
    if (!key) return;
    int ends[2];
    if (pipe2(ends, O_CLOEXEC) != 0) {
      throw RuntimeFault(std::string("cannot hand on the run's key: pipe: ") +
                         std::strerror(errno));
    }
    const std::string text = key->Hex() + "\n";  // far below a pipe's buffer: never blocks
    const bool written =
        write(ends[1], text.data(), text.size()) == static_cast<ssize_t>(text.size());
    close(ends[1]);
    read_end_ = ends[0];
    if (!written) throw RuntimeFault("cannot hand on the run's key: writing its pipe failed");
  }
  ~KeyPipe() {
    if (read_end_ >= 0) close(read_end_);
  }
  KeyPipe(const KeyPipe&) = delete;
  KeyPipe& operator=(const KeyPipe&) = delete;

  int read_end() const { return read_end_; }
  // What the child's environment says of it.
  std::vector<std::string> Environment() const {
    if (read_end_ < 0) return {std::string(kInsecureVariable) + "=1"};
    return {std::string(kKeyDescriptorVariable) + "=" + std::to_string(kKeyDescriptor)};
  }

 private:
  int read_end_ = -1;
};

// A child of this run with the run's key.
std::unique_ptr<ChildProcess> StartWithKey(const std::optional<MessageKey>& key, std::string name,
                                           const std::string& program,
                                           const std::vector<std::string>& args,
                                           std::vector<std::string> environment,
                                           ChildOutput output) {
  const KeyPipe pipe(key);
  const std::vector<std::string> key_environment = pipe.Environment();
  environment.insert(environment.end(), key_environment.begin(), key_environment.end());
  return std::make_unique<ChildProcess>(std::move(name), program, args, environment, output,
                                        pipe.read_end(), kKeyDescriptor);
}

std::vector<std::string> CtrlArguments(const std::string& controller,
                                       const LcmExperimentOptions& options) {
  std::vector<std::string> args{
      "--controller",  controller,         "--scenario",           options.scenario, "--lcm-url",
      options.lcm_url, "--channel-prefix", options.channel_prefix, "--quiet"};
  if (options.insecure) args.push_back("--insecure");
  if (!options.config_path.empty()) args.insert(args.end(), {"--config", options.config_path});
  AddOverrides(options, &args);
  if (options.ideal_inner_loop) args.push_back("--ideal-inner-loop");
  return args;
}

std::vector<std::string> SimArguments(const LcmExperimentOptions& options) {
  std::vector<std::string> args{"--mode",           "lockstep",
                                "--duration",       FormatNumber(options.duration_s, 17),
                                "--period",         FormatNumber(options.period_s, 17),
                                "--lcm-url",        options.lcm_url,
                                "--channel-prefix", options.channel_prefix,
                                "--quiet"};
  if (!options.model_path.empty()) args.insert(args.end(), {"--model", options.model_path});
  if (options.ideal_inner_loop) args.push_back("--ideal-inner-loop");
  if (options.insecure) args.push_back("--insecure");
  // An outside controller has no scenario of its own: the sim owns it (one owner per run).
  if (!options.controller_command.empty()) {
    args.insert(args.end(), {"--scenario", options.scenario});
    if (!options.config_path.empty()) args.insert(args.end(), {"--config", options.config_path});
    AddOverrides(options, &args);
  }
  return args;
}

// The controller process: nhms-ctrl, or the outside program told where to meet the sim.
std::unique_ptr<ChildProcess> StartController(const std::string& controller,
                                              const LcmExperimentOptions& options,
                                              const std::optional<MessageKey>& key) {
  if (options.controller_command.empty()) {
    return StartWithKey(key, "nhms-ctrl (" + controller + ")", Program(options, "nhms-ctrl"),
                        CtrlArguments(controller, options), {}, ChildOutput::kOurStderr);
  }
  const std::string& program = options.controller_command.front();
  return StartWithKey(
      key, "the controller command (" + program + ")", program,
      std::vector<std::string>(options.controller_command.begin() + 1,
                               options.controller_command.end()),
      {"LCM_DEFAULT_URL=" + options.lcm_url, "NHMS_CHANNEL_PREFIX=" + options.channel_prefix},
      ChildOutput::kOurStderr);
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
// isolation). The run's sim loads its model meanwhile and listens as long; the controller starts
// after this listening has. The sim's output is captured, so the refusal is one line, this
// process's.
void RequireChannelsOfItsOwn(LcmTransport& transport, const ChannelNames& channels, pid_t own_sim) {
  const std::optional<sensor_t> other = HearAnotherSim(
      transport, channels.sensor,
      [own_sim](const sensor_t& m) { return ProcessOfSession(m.sim_session) == own_sim; });
  if (!other) return;
  throw InputError(DescribeLiveSim(channels.sensor, *other) +
                   ": give this run channels of its own (--channel-prefix)");
}

}  // namespace

void CheckRunsInTheSim(const std::vector<std::string>& controllers,
                       const LcmExperimentOptions& options) {
  std::vector<std::string> args{"--check", "--scenario", options.scenario};
  if (!options.model_path.empty()) args.insert(args.end(), {"--model", options.model_path});
  if (!options.config_path.empty()) args.insert(args.end(), {"--config", options.config_path});
  AddOverrides(options, &args);
  for (const std::string& name : controllers) args.insert(args.end(), {"--controller", name});
  ChildProcess check("nhms-sim --check", Program(options, "nhms-sim"), args,
                     {kStructuredDiagnostics}, ChildOutput::kCaptured);
  DiagnosticReader said(stderr);
  said.Take(check.ReadOutputToEnd());
  said.Finish();
  if (check.status()->ok()) return;
  if (const auto refusal = Refusal(check, said)) throw InputError(*refusal);
  throw RuntimeFault(check.name() + " failed (" + check.status()->Describe() + ")" +
                     (said.diagnostic() ? ": " + said.diagnostic()->message : std::string()));
}

LcmRun RunLcmExperiment(const std::string& controller, const LcmExperimentOptions& options) {
  const std::int64_t periods =
      RequirePeriodsIn("--duration", options.duration_s, options.period_s, "the run's period");
  const bool outside = !options.controller_command.empty();
  if (!outside) Program(options, "nhms-ctrl");  // InputError before anything starts
  const std::string sim_program = Program(options, "nhms-sim");

  // Listening before either child starts, so no message of the run is missed; only the run's own
  // signed messages make its trace.
  const std::optional<MessageKey> key =
      options.insecure ? std::nullopt : std::optional<MessageKey>(MessageKey::Fresh());
  LcmTransport transport(options.lcm_url);
  if (key) transport.Authenticate(*key);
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
    everything =
        std::make_unique<RawSubscription>(transport, channels.prefix + ".*", options.on_message);
  }
  const auto whole = [&] {
    return run.final_status && sensor_seqs.whole() &&
           (outside ? command_seqs.whole() : state_seqs.whole());
  };

  const auto interrupted = [&] { return options.stop_requested && options.stop_requested(); };
  // The sim first: it loads its model and listens for another sim (publishing nothing) while
  // this process listens too and then starts the controller, so the controller is there for its
  // first sensor message (else lockstep repeats it; an outside controller may take longer).
  const std::string sim_name =
      "nhms-sim (" + (outside ? options.controller_command.front() : controller) + ")";
  const std::unique_ptr<ChildProcess> sim_process =
      StartWithKey(key, sim_name, sim_program, SimArguments(options), {kStructuredDiagnostics},
                   ChildOutput::kCaptured);
  ChildProcess& sim = *sim_process;
  DiagnosticReader sim_said(stderr);  // its notes relayed as they come, its end kept
  const auto relay_sim_output = [&] { sim_said.Take(sim.ReadAvailableOutput()); };
  // Once the sim is stopped: what it said on its way out.
  const auto relay_sim_last_words = [&] {
    sim_said.Take(sim.ReadOutputToEnd());
    sim_said.Finish();
    RelayDiagnostic(sim_said);
  };
  try {
    RequireChannelsOfItsOwn(transport, channels, sim.pid());
  } catch (const InputError&) {
    sim.Stop(std::chrono::milliseconds(0));  // still listening: gone before it publishes
    throw;
  }
  const std::unique_ptr<ChildProcess> ctrl_process = StartController(controller, options, key);
  ChildProcess& ctrl = *ctrl_process;
  const std::string run_name = outside ? ctrl.name() : controller;
  // Asleep between the children's exits and kPollPeriod; the messages queued meanwhile are
  // handled in one go, so this process wakes ~50 times a second, not at every message.
  while (!sim.Exited()) {
    ChildProcess::WaitForAny(
        ctrl.Exited() ? std::vector<ChildProcess*>{&sim} : std::vector<ChildProcess*>{&sim, &ctrl},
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
  sim_said.Take(sim.ReadOutputToEnd());
  sim_said.Finish();
  if (!sim.status()->ok()) {
    const std::string ctrl_note =
        ctrl.Exited() ? " (" + ctrl.name() + " had exited: " + ctrl.status()->Describe() + ")" : "";
    ctrl.Stop(options.stop_grace);
    // Refused before its first period (e.g. another sim heard after this process listened): its
    // refusal is this run's.
    if (const auto refusal = Refusal(sim, sim_said); refusal && sensor_seqs.none()) {
      throw InputError(*refusal);
    }
    RelayDiagnostic(sim_said);
    throw RuntimeFault(sim.name() + " died: " + sim.status()->Describe() + ctrl_note);
  }
  RelayDiagnostic(sim_said);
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
                       channels.prefix +
                       "*) came back incomplete: " + std::to_string(traces.size()) + " run(s), " +
                       std::to_string(recorded) + " of " + std::to_string(periods) +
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
