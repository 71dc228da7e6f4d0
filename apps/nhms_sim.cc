// nhms-sim: the plant process (docs/interfaces.md). Loads the MJCF and steps MuJoCo with the
// plugins; either open loop from a voltage schedule (--open-loop, no LCM), or as the plant end of
// the LCM loop (--mode lockstep|realtime; src/nodes/lockstep_sim.h and realtime_sim.h say how).
// With
// --scenario it owns the scenario and publishes the reference with each sensor message
// (NHMS_REFERENCE), for a controller that has no trajectory filter of its own.
// SIGINT/SIGTERM end an LCM run cleanly: the final sim status, then exit 0. --check answers, for
// nhms-run over LCM (which loads no plant), whether runs of a config would start on this model.
// Over LCM it says on stdout what it is and does (one start line; waiting for a controller,
// paired, lost; nodes/peer_announcer.h) unless --quiet.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "nhms/control/config_overrides.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/output_file.h"
#include "nhms/core/program.h"
#include "nhms/core/project_files.h"
#include "nhms/core/stop_signal.h"
#include "nhms/experiment/open_loop_experiment.h"
#include "nhms/experiment/run_limits.h"
#include "nhms/experiment/voltage_schedule.h"
#include "nhms/nodes/control_node.h"
#include "nhms/nodes/lockstep_sim.h"
#include "nhms/nodes/peer_announcer.h"
#include "nhms/nodes/realtime_priority.h"
#include "nhms/nodes/realtime_sim.h"
#include "nhms/nodes/reference_publisher.h"
#include "nhms/nodes/sim_node.h"
#include "nhms/plant/plant.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/key_options.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/lcm_url.h"
#include "nhms/transport/session_id.h"

namespace {

// The flags; their defaults are the library's option structs' (nhms::SimOptions, LockstepOptions).
struct SimOptions {
  std::string model;  // empty: models/nhms.xml (ProjectFile)
  std::string lcm_url = nhms::DefaultLcmUrl();
  std::string channel_prefix = nhms::kDefaultChannelPrefix;
  std::string mode = "realtime";
  double rate_hz = 1 / nhms::SimOptions{}.period_s;
  // The control period, s: --period exactly as given (nhms-run passes its config's, 17 digits),
  // else 1 / --rate. One value then serves the node, the reference and the checks.
  double period_s = 0;
  double duration_s = 0;
  double realtime_factor = 1;
  bool ideal_inner_loop = false;
  int lockstep_timeout_ms = static_cast<int>(nhms::LockstepOptions{}.timeout.count());
  int lockstep_retries = nhms::LockstepOptions{}.retries;
  int watchdog_ms = static_cast<int>(nhms::SimOptions{}.takeover_after.count());
  int realtime_priority = 0;  // SCHED_FIFO priority; 0: an ordinary process
  std::string scenario;       // empty: the controller owns the scenario
  std::string config_path;    // the run's controller config; empty: the default (if one is needed)
  bool check = false;         // check runs of `controllers` against the model, then exit
  std::vector<std::string> controllers;  // --check: the runs' controllers; none: control_period
  std::string open_loop_csv;
  std::string output_csv;
  nhms::KeyFlags key;                  // --key FILE, --insecure
  std::vector<std::string> overrides;  // --set KEY=VALUE on the controller config
  bool quiet = false;
};

nhms::ControllerConfig LoadConfig(const SimOptions& options) {
  return nhms::LoadControllerConfig(
      options.config_path.empty() ? nhms::DefaultControllerConfigPath() : options.config_path,
      options.overrides);
}

// The start line: the mode, where it publishes, the model and the period.
std::string StartLine(const SimOptions& options, const nhms::Plant& plant, std::int64_t session) {
  std::string mode = options.mode;
  if (options.mode == "realtime" && options.realtime_factor != 1) {
    mode += " x" + nhms::FormatNumber(options.realtime_factor);
  }
  return "nhms-sim: " + mode + " on " + options.lcm_url + ", channels " + options.channel_prefix +
         "*, model " + plant.source() + ", period " + nhms::FormatNumber(options.period_s) +
         " s (" + nhms::FormatNumber(1 / options.period_s) + " Hz), " +
         (options.duration_s > 0 ? nhms::FormatNumber(options.duration_s) + " s simulated"
                                 : std::string("until stopped")) +
         (options.ideal_inner_loop ? ", ideal inner loop" : "") +
         (options.scenario.empty() ? "" : ", scenario " + options.scenario) + ", " +
         nhms::DescribeSession(session);
}

// --check: exit 0 when every run would start (the model's checks of nhms-run, run_limits.h); the
// refusal is the one line any run would give.
int RunCheck(const SimOptions& options) {
  const auto plant = nhms::Plant::FromFile(options.model);
  const nhms::ControllerConfig config = LoadConfig(options);
  std::vector<nhms::RunPeriod> periods;
  for (const std::string& name : options.controllers) {
    periods.push_back(nhms::RunPeriodOf(config, name));
  }
  if (periods.empty()) periods.push_back(nhms::RunPeriodOf(config, ""));  // an outside controller
  nhms::CheckRunsAgainstModel(config, periods, options.scenario, *plant);
  return nhms::kExitOk;
}

// --scenario: the reference publisher of the scenario, its filter at the sim's period and the
// config's cutoff. A setpoint scenario takes the config's range, which the model's stroke bounds.
std::unique_ptr<nhms::ReferencePublisher> MakeReferencePublisher(
    const SimOptions& options, const std::optional<nhms::ControllerConfig>& config,
    const nhms::Plant& plant, nhms::LcmTransport& transport, const nhms::ChannelNames& channels) {
  if (options.scenario.empty()) return nullptr;
  if (options.scenario == nhms::kSetpointScenario || nhms::IsScenarioFile(options.scenario)) {
    nhms::CheckSetpointStroke(*config, plant.parameters().stroke, plant.source());
  }
  nhms::ScenarioLimits limits = nhms::ScenarioLimitsOf(*config);
  limits.period_s = options.period_s;
  return std::make_unique<nhms::ReferencePublisher>(transport, channels,
                                                    nhms::MakeScenario(options.scenario, limits),
                                                    limits.period_s, config->bessel_cutoff);
}

int RunOpenLoop(const SimOptions& options) {
  nhms::CheckOutputPath({"--output", options.output_csv},
                        {{"--open-loop", options.open_loop_csv}, {"--model", options.model}});
  const auto plant = nhms::Plant::FromFile(options.model);
  const nhms::OpenLoopOptions open_loop{options.rate_hz, options.duration_s};
  nhms::CheckOpenLoopOptions(*plant, open_loop);
  nhms::RequireRunSteps("--duration", options.duration_s, *plant);
  // The whole input is checked before the output exists: a refused schedule leaves no file.
  const auto schedule =
      nhms::VoltageSchedule::FromFile(options.open_loop_csv, nhms::VoltageColumns(*plant));
  nhms::OutputFile output(options.output_csv);
  std::ofstream out(output.temporary_path());  // the temporary file, renamed when complete
  if (!out) throw nhms::RuntimeFault(options.output_csv + ": cannot write the output");
  nhms::RunOpenLoopExperiment(*plant, schedule, open_loop, out);
  out.close();
  if (!out) throw nhms::RuntimeFault(options.output_csv + ": writing the output failed");
  output.Commit();
  return nhms::kExitOk;
}

int RunLcm(const SimOptions& options) {
  nhms::InstallStopSignals();
  nhms::StopWithParent();
  const auto plant = nhms::Plant::FromFile(options.model);
  nhms::RequireRunSteps("--duration", options.duration_s, *plant);  // 0: until stopped
  // The config the run names, or the default one a scenario needs; a named one must agree with
  // the model on u_max, as nhms-run checks.
  std::optional<nhms::ControllerConfig> config;
  const bool config_named = !options.config_path.empty() || !options.overrides.empty();
  if (config_named || !options.scenario.empty()) config = LoadConfig(options);
  if (config_named) {
    nhms::CheckValveRange(*config, plant->parameters().u_max, plant->source());
  }
  // Priority before LCM starts: its receive thread inherits it (realtime_priority.h).
  const nhms::MessageKeyChoice key = nhms::ChooseMessageKey(options.key, "nhms-sim");
  if (options.realtime_priority > 0) nhms::EnterRealtimePriority(options.realtime_priority);
  nhms::LcmTransport transport(options.lcm_url);
  nhms::ApplyMessageKey(key, transport);
  const nhms::ChannelNames channels(options.channel_prefix);
  nhms::SimOptions sim;
  sim.period_s = options.period_s;
  sim.duration_s = options.duration_s;
  sim.ideal_inner_loop = options.ideal_inner_loop;
  std::FILE* talk = options.quiet ? nullptr : stdout;
  nhms::PeerAnnouncer peer(talk, "nhms-sim", "controller",
                           "on " + channels.command + " (" + options.lcm_url + ")");
  const nhms::SimNode* announced = nullptr;  // the node, once it runs
  sim.stop_requested = [&] {  // polled between waits: the peer's changes are said there too
    if (announced != nullptr) peer.Update(announced->gate().partner());
    return nhms::StopRequested();
  };
  sim.takeover_after = std::chrono::milliseconds(options.watchdog_ms);
  nhms::SimNode node(*plant, transport, channels, options.mode, sim);
  const auto references = MakeReferencePublisher(options, config, *plant, transport, channels);
  node.PublishReferences(references.get());
  node.RefuseIfAnotherSimIsLive();
  if (talk != nullptr) {
    // How its messages are signed, or loudly that they are not (key_options.h).
    std::fprintf(talk, "%s, %s\n", StartLine(options, *plant, node.session()).c_str(),
                 key.description.c_str());
    std::fflush(talk);
  }
  announced = &node;
  if (options.mode == "lockstep") {
    nhms::LockstepOptions lockstep;
    lockstep.timeout = std::chrono::milliseconds(options.lockstep_timeout_ms);
    lockstep.retries = options.lockstep_retries;
    nhms::RunLockstep(node, lockstep);
  } else {
    nhms::RealtimeOptions realtime;
    realtime.realtime_factor = options.realtime_factor;
    realtime.watchdog = std::chrono::milliseconds(options.watchdog_ms);
    nhms::RunRealtime(node, realtime);
  }
  if (references && references->setpoints_refused() > 0) {
    std::fprintf(stderr,
                 "nhms-sim: refused %lld setpoint(s), not finite or beyond the stroke less its "
                 "margin (each answered on its channel with the reason)\n",
                 static_cast<long long>(references->setpoints_refused()));
  }
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-sim", [&] {
    SimOptions options;
    CLI::App app{
        "nhms-sim: the hydraulic plant, stepped by MuJoCo with the valve, chamber and "
        "LuGre plugins"};
    app.add_option("--model", options.model, "MJCF model (default models/nhms.xml)");
    auto* lcm_url =
        app.add_option("--lcm-url", options.lcm_url, "LCM provider URL")->capture_default_str();
    auto* prefix = app.add_option("--channel-prefix", options.channel_prefix, "LCM channel prefix")
                       ->capture_default_str();
    auto* mode = app.add_option("--mode", options.mode, "lockstep or realtime")
                     ->check(CLI::IsMember({"lockstep", "realtime"}))
                     ->capture_default_str();
    auto* rate =
        app.add_option("--rate", options.rate_hz, "control rate, Hz")->capture_default_str();
    auto* period = app.add_option("--period", options.period_s,
                                  "control period, s, in place of --rate (exact: nhms-run passes "
                                  "its config's control period)");
    period->excludes(rate);
    app.add_option("--duration", options.duration_s, "simulated time, s (0 = until stopped)")
        ->capture_default_str();
    auto* factor = app.add_option("--realtime-factor", options.realtime_factor,
                                  "realtime mode: simulated s per wall-clock s")
                       ->capture_default_str();
    auto* ideal = app.add_flag("--ideal-inner-loop", options.ideal_inner_loop,
                               "the plant takes the command's desired load pressure (valve and "
                               "chambers bypassed)");
    auto* timeout = app.add_option("--lockstep-timeout-ms", options.lockstep_timeout_ms,
                                   "lockstep: wait this long for the answer before repeating "
                                   "the sensor message, ms")
                        ->capture_default_str();
    auto* retries = app.add_option("--lockstep-retries", options.lockstep_retries,
                                   "lockstep: repeats of one sensor message before giving up "
                                   "(exit 3)")
                        ->capture_default_str();
    auto* watchdog = app.add_option("--watchdog-ms", options.watchdog_ms,
                                    "realtime: no command for this long puts the valve to 0 V; "
                                    "either mode: then another controller may take over, ms")
                         ->capture_default_str();
    auto* priority = app.add_option("--realtime-priority", options.realtime_priority,
                                    "realtime: run under SCHED_FIFO at this priority (1-99), "
                                    "memory locked; 0: an ordinary process")
                         ->capture_default_str();
    auto* scenario = app.add_option("--scenario", options.scenario,
                                    "paper | setpoint | FILE.csv: own the scenario and publish "
                                    "its reference with each sensor message (NHMS_REFERENCE), "
                                    "for a controller that has none (default: none)");
    auto* config = app.add_option("--config", options.config_path,
                                  "controller YAML: --scenario takes the Bessel cutoff and the "
                                  "setpoint range from it, --check checks it (default "
                                  "config/controllers.yaml)");
    auto* check = app.add_flag("--check", options.check,
                               "check, without LCM, that runs of --config's controllers would "
                               "start on --model (u_max, each period on the timestep grid, the "
                               "setpoint stroke for --scenario setpoint), then exit: 0 or 2");
    auto* set = app.add_option("--set", options.overrides,
                               "KEY=VALUE: change one key of the controller config, as nhms-ctrl "
                               "--set (repeatable; nhms-run passes its own)");
    auto* quiet = app.add_flag("--quiet", options.quiet,
                               "print nothing on stdout (no start line, no waiting, paired or "
                               "lost lines)");
    app.add_option("--controller", options.controllers,
                   "--check: a run's controller, for its control period (repeatable; none: "
                   "control_period)")
        ->needs(check);
    check->excludes(period, rate);
    auto* open_loop = app.add_option("--open-loop", options.open_loop_csv,
                                     "open-loop experiment, no LCM: voltage schedule CSV 't,u' "
                                     "('t,N1,N2,...' for a model of several cylinders)");
    auto* output = app.add_option("--output", options.output_csv,
                                  "open-loop experiment: output CSV, one row per control period");
    open_loop->needs(output);
    output->needs(open_loop);
    nhms::AddKeyFlags(app, options.key);
    for (CLI::Option* lcm_only : {lcm_url, prefix, mode, factor, ideal, timeout, retries, watchdog,
                                  priority, scenario, config, period, check, set, quiet,
                                  app.get_option("--key"), app.get_option("--insecure")}) {
      open_loop->excludes(lcm_only);
    }
    nhms::ParseCommandLine(app, argc, argv);
    // The control period's range of every config (control_period), and a day and more of run.
    nhms::RequireFlagRange("--rate", options.rate_hz, 10, 10000, "Hz");
    if (app.count("--period") > 0) {
      nhms::RequireFlagRange("--period", options.period_s, 1e-4, 0.1, "s");
    } else {
      options.period_s = 1 / options.rate_hz;
    }
    nhms::RequireFlagRange("--duration", options.duration_s, 0, nhms::kMaxFlagDurationS,
                           "s (0: until stopped)");
    // Far slower, a period's wait would outlast any stop request; far faster, no realtime.
    nhms::RequireFlagRange("--realtime-factor", options.realtime_factor, 0.01, 100,
                           "simulated s per wall-clock s");
    nhms::RequireFlagValue("--lockstep-timeout-ms", options.lockstep_timeout_ms,
                           options.lockstep_timeout_ms >= 1, ">= 1");
    nhms::RequireFlagValue("--lockstep-retries", options.lockstep_retries,
                           options.lockstep_retries >= 0, ">= 0");
    nhms::RequireFlagValue("--realtime-priority", options.realtime_priority,
                           options.realtime_priority >= 0, ">= 0 (0: off)");
    nhms::RequireFlagValue("--watchdog-ms", options.watchdog_ms, options.watchdog_ms >= 1, ">= 1");

    if (options.model.empty()) options.model = nhms::ProjectFile("models/nhms.xml");
    if (options.check) return RunCheck(options);
    return options.open_loop_csv.empty() ? RunLcm(options) : RunOpenLoop(options);
  });
}
