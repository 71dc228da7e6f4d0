// nhms-sim: the plant process (docs/interfaces.md). Loads the MJCF and steps MuJoCo with the plugins;
// either open loop from a voltage schedule (--open-loop, no LCM), or as the plant end of the LCM
// loop (--mode lockstep|realtime; src/nodes/lockstep_sim.h and realtime_sim.h say how). With
// --scenario it owns the scenario and publishes the reference with each sensor message
// (NHMS_REFERENCE), for a controller that has no trajectory filter of its own.
// SIGINT/SIGTERM end an LCM run cleanly: the final sim status, then exit 0. --check answers, for
// nhms-run over LCM (which loads no plant), whether runs of a config would start on this model.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nhms/control/controller_config.h"
#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/core/project_files.h"
#include "nhms/core/stop_signal.h"
#include "nhms/experiment/open_loop_experiment.h"
#include "nhms/experiment/run_limits.h"
#include "nhms/experiment/voltage_schedule.h"
#include "nhms/figures/output_paths.h"
#include "nhms/nodes/control_node.h"
#include "nhms/nodes/lockstep_sim.h"
#include "nhms/nodes/realtime_priority.h"
#include "nhms/nodes/realtime_sim.h"
#include "nhms/nodes/reference_publisher.h"
#include "nhms/nodes/sim_node.h"
#include "nhms/plant/plant.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/lcm_url.h"

namespace {

// Before the first sensor message: the time to hear another sim on these channels (20 of its
// periods at 200 Hz; a lockstep sim waiting for its controller repeats every 10 ms).
constexpr auto kListenForAnotherSim = std::chrono::milliseconds(100);

struct SimOptions {
  std::string model;  // empty: models/nhms.xml (ProjectFile)
  std::string lcm_url = nhms::DefaultLcmUrl();
  std::string channel_prefix = nhms::kDefaultChannelPrefix;
  std::string mode = "realtime";
  double rate_hz = 200;
  // The control period, s: --period exactly as given (nhms-run passes its config's, 17 digits), else
  // 1 / --rate. One value then serves the node, the reference and the checks.
  double period_s = 0;
  double duration_s = 0;
  double realtime_factor = 1;
  bool ideal_inner_loop = false;
  int lockstep_timeout_ms = 10;
  int lockstep_retries = 500;
  int watchdog_ms = 50;
  int realtime_priority = 0;  // SCHED_FIFO priority; 0: an ordinary process
  std::string scenario;     // empty: the controller owns the scenario
  std::string config_path;  // the run's controller config; empty: the default (if one is needed)
  bool check = false;       // check runs of `controllers` against the model, then exit
  std::vector<std::string> controllers;  // --check: the runs' controllers; none: control_period
  std::string open_loop_csv;
  std::string output_csv;
};

nhms::ControllerConfig LoadConfig(const SimOptions& options) {
  return nhms::LoadControllerConfig(
      options.config_path.empty() ? nhms::DefaultControllerConfigPath() : options.config_path);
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
  if (options.scenario == nhms::kSetpointScenario) {
    nhms::CheckSetpointStroke(*config, plant.parameters().stroke, plant.source());
  }
  nhms::ScenarioLimits limits = nhms::ScenarioLimitsOf(*config);
  limits.period_s = options.period_s;
  return std::make_unique<nhms::ReferencePublisher>(
      transport, channels, nhms::MakeScenario(options.scenario, limits), limits.period_s,
      config->bessel_cutoff);
}

int RunOpenLoop(const SimOptions& options) {
  nhms::RequireDistinctFiles("--open-loop", options.open_loop_csv, "--output", options.output_csv);
  const auto plant = nhms::Plant::FromFile(options.model);
  const nhms::OpenLoopOptions open_loop{options.rate_hz, options.duration_s};
  nhms::CheckOpenLoopOptions(*plant, open_loop);
  // The whole input is checked before the output exists: a refused schedule leaves no file.
  const auto schedule =
      nhms::VoltageSchedule::FromFile(options.open_loop_csv, nhms::VoltageColumns(*plant));
  std::ofstream out(options.output_csv);
  if (!out) throw nhms::InputError(options.output_csv + ": cannot write the output");
  nhms::RunOpenLoopExperiment(*plant, schedule, open_loop, out);
  out.close();
  if (!out) throw nhms::RuntimeFault(options.output_csv + ": writing the output failed");
  return nhms::kExitOk;
}

int RunLcm(const SimOptions& options) {
  nhms::InstallStopSignals();
  nhms::StopWithParent();
  const auto plant = nhms::Plant::FromFile(options.model);
  // The config the run names, or the default one a scenario needs; a named one must agree with
  // the model on u_max, as nhms-run checks.
  std::optional<nhms::ControllerConfig> config;
  if (!options.config_path.empty() || !options.scenario.empty()) config = LoadConfig(options);
  if (!options.config_path.empty()) {
    nhms::CheckValveRange(*config, plant->parameters().u_max, plant->source());
  }
  // Priority before LCM starts: its receive thread inherits it (realtime_priority.h).
  if (options.realtime_priority > 0) nhms::EnterRealtimePriority(options.realtime_priority);
  nhms::LcmTransport transport(options.lcm_url);
  const nhms::ChannelNames channels(options.channel_prefix);
  nhms::SimOptions sim;
  sim.period_s = options.period_s;
  sim.duration_s = options.duration_s;
  sim.ideal_inner_loop = options.ideal_inner_loop;
  sim.stop_requested = nhms::StopRequested;
  sim.takeover_after = std::chrono::milliseconds(options.watchdog_ms);
  nhms::SimNode node(*plant, transport, channels, options.mode, sim);
  const auto references = MakeReferencePublisher(options, config, *plant, transport, channels);
  node.PublishReferences(references.get());
  node.RefuseIfAnotherSimIsLive(kListenForAnotherSim);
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
    std::fprintf(stderr, "nhms-sim: refused %lld setpoint(s) beyond the stroke less its margin\n",
                 static_cast<long long>(references->setpoints_refused()));
  }
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-sim", [&] {
    SimOptions options;
    CLI::App app{"nhms-sim: the hydraulic plant, stepped by MuJoCo with the valve, chamber and "
                 "LuGre plugins"};
    app.add_option("--model", options.model, "MJCF model (default models/nhms.xml)");
    auto* lcm_url =
        app.add_option("--lcm-url", options.lcm_url, "LCM provider URL")->capture_default_str();
    auto* prefix = app.add_option("--channel-prefix", options.channel_prefix, "LCM channel prefix")
                       ->capture_default_str();
    auto* mode = app.add_option("--mode", options.mode, "lockstep or realtime")
                     ->check(CLI::IsMember({"lockstep", "realtime"}))
                     ->capture_default_str();
    auto* rate = app.add_option("--rate", options.rate_hz, "control rate, Hz")->capture_default_str();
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
    for (CLI::Option* lcm_only : {lcm_url, prefix, mode, factor, ideal, timeout, retries, watchdog,
                                   priority, scenario, config, period, check}) {
      open_loop->excludes(lcm_only);
    }
    nhms::ParseCommandLine(app, argc, argv);
    nhms::RequireFlagValue("--rate", options.rate_hz, options.rate_hz > 0, "> 0");
    if (app.count("--period") > 0) {
      nhms::RequireFlagValue("--period", options.period_s, options.period_s > 0, "> 0");
    } else {
      options.period_s = 1 / options.rate_hz;
    }
    nhms::RequireFlagValue("--duration", options.duration_s, options.duration_s >= 0, ">= 0");
    nhms::RequireFlagValue("--realtime-factor", options.realtime_factor,
                           options.realtime_factor > 0, "> 0");
    nhms::RequireFlagValue("--lockstep-timeout-ms", options.lockstep_timeout_ms,
                           options.lockstep_timeout_ms >= 1, ">= 1");
    nhms::RequireFlagValue("--lockstep-retries", options.lockstep_retries,
                           options.lockstep_retries >= 0, ">= 0");
    nhms::RequireFlagValue("--realtime-priority", options.realtime_priority,
                           options.realtime_priority >= 0, ">= 0 (0: off)");
    nhms::RequireFlagValue("--watchdog-ms", options.watchdog_ms, options.watchdog_ms >= 1,
                           ">= 1");

    if (options.model.empty()) options.model = nhms::ProjectFile("models/nhms.xml");
    if (options.check) return RunCheck(options);
    return options.open_loop_csv.empty() ? RunLcm(options) : RunOpenLoop(options);
  });
}
