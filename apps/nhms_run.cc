// nhms-run: one command for a whole experiment (docs/interfaces.md). Runs each controller on the
// scenario, in process or as two processes over LCM, and reports the figures of merit.

#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include "nhms/control/config_overrides.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/control/op_count.h"
#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/core/project_files.h"
#include "nhms/core/stop_signal.h"
#include "nhms/excitation/excited_controller.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/experiment/command_line.h"
#include "nhms/experiment/lcm_experiment.h"
#include "nhms/experiment/run_limits.h"
#include "nhms/experiment/simulated_time_log.h"
#include "nhms/figures/output_paths.h"
#include "nhms/figures/run_report.h"
#include "nhms/figures/run_summary.h"
#include "nhms/monitor/progress_line.h"
#include "nhms/nodes/control_node.h"
#include "nhms/plant/plant.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/event_log_writer.h"
#include "nhms/transport/key_options.h"
#include "nhms/transport/lcm_url.h"

namespace {

struct Options {
  std::string scenario = nhms::kPaperScenario;
  std::optional<std::string> windows;  // "0-9,9-11"; none: the scenario's
  std::vector<std::string> controllers;
  std::string transport = "inproc";
  bool ideal_inner_loop = false;
  bool json = false;
  bool count_ops = false;
  double duration_s = 0;  // s, when duration_given; else the scenario's
  bool duration_given = false;
  std::string model_path;
  std::string config_path;
  std::string csv_path;
  std::string plot_dir;
  std::string log_path;
  std::string lcm_url = nhms::DefaultLcmUrl();
  std::string channel_prefix = nhms::kDefaultChannelPrefix;
  std::string controller_command;  // an outside controller's command line; empty: nhms-ctrl
  std::string controller_name;     // its name in the summary; empty: the name its commands carry
  bool insecure = false;           // --transport lcm: no key, nothing signed or checked
  std::string excite_path;         // an excitation (t,u) added to the controllers' voltage
  std::vector<std::string> overrides;  // --set KEY=VALUE on the controller config
};

// The config's period for a controller of the project, or for an outside one (controller_command
// given): control_period.
nhms::RunPeriod PeriodOf(const nhms::ControllerConfig& config, const Options& options,
                         const std::string& controller) {
  return nhms::RunPeriodOf(config, options.controller_command.empty() ? controller : "");
}

// A controller that drives the valve directly (pi, bs2) has no pressure loop to make ideal:
// with --ideal-inner-loop "all" leaves it out and naming it is refused.
bool HasPressureLoop(const std::string& controller) {
  return nhms::FindController(controller).sends_desired_pressure;
}

std::vector<std::string> ExpandControllers(const std::vector<std::string>& requested,
                                           bool ideal_inner_loop) {
  std::vector<std::string> names;
  for (const std::string& name : requested.empty() ? std::vector<std::string>{"all"} : requested) {
    if (name != "all") {
      // Known before any child process starts.
      if (ideal_inner_loop && !HasPressureLoop(name)) {
        throw nhms::InputError("--controller " + name +
                               ": sends no desired pressure, so it has "
                               "no pressure loop to make ideal (--ideal-inner-loop)");
      }
      names.push_back(name);
      continue;
    }
    for (const std::string& n : nhms::ControllerNames()) {
      if (!ideal_inner_loop || HasPressureLoop(n)) names.push_back(n);
    }
  }
  return names;
}

// --transport lcm: nhms-sim and nhms-ctrl as two child processes in lockstep.
nhms::LcmExperimentOptions LcmOptions(const Options& options) {
  nhms::LcmExperimentOptions lcm;
  lcm.lcm_url = options.lcm_url;
  lcm.channel_prefix = options.channel_prefix;
  // The child may start elsewhere: a scenario file by its absolute path.
  lcm.scenario = nhms::IsScenarioFile(options.scenario)
                     ? std::filesystem::absolute(options.scenario).string()
                     : options.scenario;
  if (!options.controller_command.empty()) {
    lcm.controller_command =
        nhms::SplitCommandLine(options.controller_command, "--controller-command");
  }
  lcm.ideal_inner_loop = options.ideal_inner_loop;
  lcm.model_path = options.model_path;
  lcm.config_path = options.config_path;
  lcm.config_overrides = options.overrides;
  lcm.stop_requested = nhms::StopRequested;
  lcm.insecure = options.insecure;
  return lcm;
}

nhms::RunTrace RunOverLcm(const std::string& controller, const Options& options,
                          const nhms::ControllerConfig& config, double duration,
                          nhms::EventLogWriter* log,
                          const std::function<void(double)>& on_progress) {
  nhms::LcmExperimentOptions lcm = LcmOptions(options);
  lcm.duration_s = duration;
  lcm.period_s = PeriodOf(config, options, controller).period_s;
  lcm.on_progress = on_progress;
  if (log != nullptr) {
    lcm.on_message = [log](const nhms::RawMessage& m) {
      log->WriteBytes(m.channel, m.receive_utime, m.data, m.size);
    };
  }
  return nhms::RunLcmExperiment(controller, lcm).trace;
}

// The files the run reads, for the outputs' checks: an output never replaces one of them.
std::vector<nhms::NamedPath> Inputs(const Options& options) {
  std::vector<nhms::NamedPath> inputs = {
      {"--model", options.model_path},
      {"--config",
       options.config_path.empty() ? nhms::DefaultControllerConfigPath() : options.config_path}};
  if (nhms::IsScenarioFile(options.scenario)) inputs.push_back({"--scenario", options.scenario});
  if (!options.excite_path.empty()) inputs.push_back({"--excite", options.excite_path});
  if (!options.controller_command.empty()) {
    for (const nhms::NamedPath& file : nhms::CommandFileInputs(
             "--controller-command",
             nhms::SplitCommandLine(options.controller_command, "--controller-command"))) {
      inputs.push_back(file);
    }
  }
  return inputs;
}

// --csv, --plot and --log, checked before any run (exit 2): none is an input or another output.
void CheckOutputs(const Options& options) {
  std::vector<nhms::NamedPath> outputs;
  if (!options.log_path.empty()) {
    outputs.push_back({"--log", options.log_path});
    nhms::CheckOutputPath(outputs.back(), Inputs(options));
  }
  nhms::CheckTraceOutputs(options.csv_path, options.plot_dir, Inputs(options), outputs);
}

// --transport lcm: the URL two processes can meet on.
void RequireSharedUrl(const std::string& url) {
  const nhms::LcmUrl parsed = nhms::ParseLcmUrl(url);
  if (parsed.provider != "udpm") {
    throw nhms::InputError("--lcm-url " + parsed.text +
                           ": --transport lcm runs nhms-sim and "
                           "nhms-ctrl as two processes, which meet only on udpm:// (" +
                           parsed.provider + ":// stays inside one process)");
  }
}

int Run(const Options& options, bool controller_command_given) {
  const bool over_lcm = options.transport == "lcm";
  const bool outside = !options.controller_command.empty();
  if (controller_command_given && !outside) {
    throw nhms::InputError(
        "--controller-command: is empty; give the controller's command line, "
        "or leave the flag out for nhms-ctrl");
  }
  if (outside) {
    if (!over_lcm) {
      throw nhms::InputError(
          "--controller-command: runs the controller as a process of its own; "
          "needs --transport lcm");
    }
    if (!options.controllers.empty()) {
      throw nhms::InputError(
          "--controller-command: runs that program as the controller; give "
          "no --controller with it");
    }
    nhms::SplitCommandLine(options.controller_command, "--controller-command");  // before any run
  } else if (!options.controller_name.empty()) {
    throw nhms::InputError("--controller-name: names the program of --controller-command");
  }
  if (over_lcm) RequireSharedUrl(options.lcm_url);
  if (options.insecure && !over_lcm) {
    throw nhms::InputError(
        "--insecure: leaves the messages between processes unsigned; needs "
        "--transport lcm");
  }
  if (options.insecure) std::fprintf(stderr, "nhms-run: %s\n", nhms::kInsecureWarning);
  if (over_lcm && !options.excite_path.empty()) {
    throw nhms::InputError(
        "--excite: adds the excitation in this process's controller; use "
        "--transport inproc");
  }
  CheckOutputs(options);
  if (over_lcm) nhms::InstallStopSignals();  // Ctrl-C stops the children, then nhms-run
  const nhms::ControllerConfig config = nhms::LoadControllerConfig(
      options.config_path.empty() ? nhms::DefaultControllerConfigPath() : options.config_path,
      options.overrides);
  // Read here too (over LCM the child reads it again): a malformed file fails before any run.
  const auto scenario = nhms::MakeScenario(options.scenario, nhms::ScenarioLimitsOf(config));
  const double duration = options.duration_given ? options.duration_s : scenario->duration();
  if (duration <= 0 && !options.duration_given) {
    throw nhms::InputError("--scenario " + options.scenario + " is open-ended: give --duration");
  }
  // The run's span is known: a window beyond it is refused before any run.
  const std::vector<nhms::TimeWindow> windows =
      nhms::WindowsOfRun(scenario->own_windows(), options.windows, duration, "--windows");
  const std::vector<std::string> names =
      outside ? std::vector<std::string>{options.controller_name}
              : ExpandControllers(options.controllers, options.ideal_inner_loop);
  if (options.count_ops && over_lcm) {
    throw nhms::InputError(
        "--count-ops: counts the controller in this process; use "
        "--transport inproc");
  }
  // Each controller at its own period (bs2's is its own), all checked before any run; what needs
  // the model by the process that has it: this one in process, the sim over LCM.
  std::vector<nhms::RunPeriod> periods;
  for (const std::string& name : names) {
    periods.push_back(PeriodOf(config, options, name));
    nhms::RequireRunDuration("--duration", duration, periods.back().period_s, config.source);
  }
  std::unique_ptr<nhms::Plant> plant;
  if (over_lcm) {
    nhms::CheckRunsInTheSim(outside ? std::vector<std::string>{} : names, LcmOptions(options));
  } else {
    plant = nhms::Plant::FromFile(options.model_path);
    nhms::CheckRunsAgainstModel(config, periods, options.scenario, *plant);
    nhms::RequireRunSteps("--duration", duration, *plant);
  }

  std::unique_ptr<nhms::EventLogWriter> log;
  std::optional<nhms::SimulatedTimeLog> inproc_log;
  if (!options.log_path.empty()) {
    log = std::make_unique<nhms::EventLogWriter>(options.log_path);
    if (!over_lcm) inproc_log.emplace(*log);
  }
  nhms::ProgressLine progress(stderr, !options.json);

  std::vector<nhms::RunTrace> traces;
  std::vector<nhms::RunSummary> summaries;
  std::vector<nhms::OpsPerUpdate> ops;  // --count-ops: one per run
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto on_progress = [&](double fraction) {
      progress.Update(names[i].empty() ? "controller command" : names[i], static_cast<int>(i + 1),
                      static_cast<int>(names.size()), fraction);
    };
    if (over_lcm) {
      traces.push_back(RunOverLcm(names[i], options, config, duration, log.get(), on_progress));
    } else {
      const auto node = options.excite_path.empty()
                            ? nhms::MakeControlNode(names[i], options.scenario, config)
                            : nhms::MakeExcitedControlNode(names[i], options.scenario, config,
                                                           options.excite_path);
      node->set_count_ops(options.count_ops);
      if (options.count_ops) ops.emplace_back();  // filled after the run
      nhms::ClosedLoopOptions loop;
      loop.duration_s = duration;
      loop.ideal_inner_loop = options.ideal_inner_loop;
      loop.channels = nhms::ChannelNames(options.channel_prefix);
      loop.on_progress = on_progress;
      if (inproc_log) loop.on_message = inproc_log->Tap();
      traces.push_back(nhms::RunClosedLoop(*plant, *node, loop));
      if (options.count_ops) ops.back() = node->ops_per_update();
      if (inproc_log) inproc_log->EndRun();
    }
    summaries.push_back(nhms::Summarize(traces.back(), traces.back().u_max, windows));
    if (options.count_ops) summaries.back().ops_per_update = ops.back();
  }
  progress.Clear();

  if (log) log->Close();
  nhms::WriteTraceOutputs(traces, options.csv_path, options.plot_dir);
  if (options.json) {
    nlohmann::ordered_json summary = nhms::ToJson(options.scenario, summaries);
    summary["set"] = options.overrides;  // what the config was changed by (--set)
    std::cout << summary.dump() << "\n";
  } else {
    std::fputs(nhms::FormatSummaryTable(summaries).c_str(), stdout);
    std::fputs(nhms::FormatOpsLines(summaries).c_str(), stdout);
  }
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-run", [&] {
    Options options;
    options.model_path = nhms::ProjectFile("models/nhms.xml");
    CLI::App app{"nhms-run: a whole experiment, plant and controller in closed loop"};
    app.add_option("--scenario", options.scenario,
                   "paper | setpoint | FILE.csv (header t,r in s and m, or t,r,interp with hold "
                   "or linear rows; the run ends at the last row)")
        ->capture_default_str();
    app.add_option(
        "--windows", options.windows,
        "figure-of-merit windows A-B in s, comma-separated, e.g. 0-9,9-11, within the run "
        "(default: the scenario's that the run covers, paper 0-9,9-11; else the whole "
        "run)");
    app.add_option("--controller", options.controllers,
                   nhms::JoinedControllerNames(" | ") + " | all (repeatable; default all)");
    app.add_option("--controller-command", options.controller_command,
                   "with --transport lcm: run this program (and its arguments, split as a shell "
                   "would, no shell) as the controller instead of nhms-ctrl, in any language; it "
                   "finds the URL in $LCM_DEFAULT_URL and the prefix in $NHMS_CHANNEL_PREFIX, the "
                   "reference on NHMS_REFERENCE (nhms-sim owns the scenario)");
    app.add_option("--controller-name", options.controller_name,
                   "--controller-command: the controller's name in the summary (default: the name "
                   "its commands carry, else the program's file name)");
    app.add_option("--transport", options.transport, "inproc | lcm")
        ->check(CLI::IsMember({"inproc", "lcm"}))
        ->capture_default_str();
    app.add_flag("--ideal-inner-loop", options.ideal_inner_loop,
                 "the plant's load pressure follows the desired one (valve and chambers bypassed)");
    app.add_flag("--json", options.json, "print the JSON summary on stdout, nothing else");
    app.add_flag("--count-ops", options.count_ops,
                 "count each update's operations on a counting scalar (inproc): a line per "
                 "run after the table, ops_per_update in the JSON");
    app.add_option("--duration", options.duration_s, "s (default: the scenario's)");
    app.add_option("--model", options.model_path, "MJCF model")->capture_default_str();
    app.add_option("--config", options.config_path,
                   "controller YAML (default config/controllers.yaml)");
    app.add_option("--excite", options.excite_path,
                   "an identification experiment: this schedule (t,u in s and V, nhms-excite) "
                   "added to each controller's valve voltage (inproc)");
    app.add_option("--set", options.overrides,
                   "KEY=VALUE: change one key of the controller config for this run, e.g. --set "
                   "pi.kp=500 (repeatable; checked like the file; echoed as \"set\" in --json)");
    app.add_option("--csv", options.csv_path, "write the traces as CSV");
    app.add_option("--plot", options.plot_dir, "write PNG figures into this folder");
    app.add_option("--log", options.log_path,
                   "write an LCM event log of every channel (read it with nhms-report)");
    app.add_option("--lcm-url", options.lcm_url, "--transport lcm: LCM provider URL")
        ->capture_default_str();
    app.add_option("--channel-prefix", options.channel_prefix,
                   "LCM channel prefix (--transport lcm: default NHMS_RUN<pid>_, the run's own)")
        ->capture_default_str();
    app.add_flag("--insecure", options.insecure,
                 "--transport lcm: a demo without keys: no message is signed or checked, so any "
                 "process on this machine can move the load (default: each run signs with a "
                 "fresh key, handed to its children on a pipe)");
    nhms::ParseCommandLine(app, argc, argv);
    options.duration_given = app.count("--duration") > 0;
    // Over LCM, channels of this run's own unless told otherwise (docs/interfaces.md, nhms-run): a
    // rig on NHMS_ on the same URL is left alone. Monitors find them by their suffixes.
    if (options.transport == "lcm" && app.count("--channel-prefix") == 0) {
      options.channel_prefix = "NHMS_RUN" + std::to_string(getpid()) + "_";
    }
    return Run(options, app.count("--controller-command") > 0);
  });
}
