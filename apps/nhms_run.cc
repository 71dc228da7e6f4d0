// nhms-run: one command for a whole experiment (INTERFACES.md). Runs each controller on the
// scenario, in process or as two processes over LCM, and reports the figures of merit.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "control/controller_config.h"
#include "control/controller_factory.h"
#include "control/scenario.h"
#include "core/errors.h"
#include "core/program.h"
#include "core/project_files.h"
#include "experiment/closed_loop.h"
#include "experiment/figures.h"
#include "experiment/run_summary.h"
#include "experiment/trace_csv.h"
#include "plant/plant.h"

namespace {

struct Options {
  std::string scenario = "paper";
  std::vector<std::string> controllers;
  std::string transport = "inproc";
  bool ideal_inner_loop = false;
  bool json = false;
  double duration_s = 0;
  std::string model_path;
  std::string config_path;
  std::string csv_path;
  std::string plot_dir;
};

// The pi baseline drives the valve directly: it has no desired pressure for an ideal inner
// loop to follow, so "all" means the cascades there and naming pi is refused.
constexpr char kNoPressureLoop[] = "pi";

std::vector<std::string> ExpandControllers(const std::vector<std::string>& requested,
                                           bool ideal_inner_loop) {
  std::vector<std::string> names;
  for (const std::string& name : requested.empty() ? std::vector<std::string>{"all"} : requested) {
    if (name != "all") {
      if (ideal_inner_loop && name == kNoPressureLoop) {
        throw nhms::InputError("--controller pi: has no pressure loop to make ideal "
                               "(--ideal-inner-loop runs casc-lugre and casc)");
      }
      names.push_back(name);
      continue;
    }
    for (const std::string& n : nhms::ControllerNames()) {
      if (!(ideal_inner_loop && n == kNoPressureLoop)) names.push_back(n);
    }
  }
  return names;
}

void PrintTable(const std::vector<nhms::RunSummary>& runs) {
  std::printf("%-11s %-6s %-6s %-6s %10s %10s %10s %10s %7s %s\n", "controller", "loop",
              "trans", "window", "MPA [m]", "APA [m]", "RMS [m]", "max [m]", "|u|max", "stable");
  for (const nhms::RunSummary& r : runs) {
    for (const auto& [window, m] : r.windows) {
      std::printf("%-11s %-6s %-6s %-6s %10.3e %10.3e %10.3e %10.3e %7.2f %s\n",
                  r.controller.c_str(), r.ideal_inner_loop ? "ideal" : "real", r.transport.c_str(),
                  window.label.c_str(), m.mpa, m.apa, m.rms, m.max, r.u_max_abs,
                  r.stable ? "yes" : "NO");
    }
  }
}

int Run(const Options& options) {
  if (options.transport != "inproc") {
    throw nhms::InputError("--transport " + options.transport + ": not available in this build");
  }
  const nhms::ControllerConfig config = nhms::LoadControllerConfig(
      options.config_path.empty() ? nhms::DefaultControllerConfigPath() : options.config_path);
  const auto plant = nhms::Plant::FromFile(options.model_path);
  const double duration = options.duration_s > 0
                              ? options.duration_s
                              : nhms::MakeScenario(options.scenario)->duration();
  if (duration <= 0) {
    throw nhms::InputError("--scenario " + options.scenario + " is open-ended: give --duration");
  }

  std::vector<nhms::RunTrace> traces;
  std::vector<nhms::RunSummary> summaries;
  for (const std::string& name : ExpandControllers(options.controllers, options.ideal_inner_loop)) {
    const auto node = nhms::MakeControlNode(name, options.scenario, config);
    nhms::ClosedLoopOptions loop;
    loop.duration_s = duration;
    loop.ideal_inner_loop = options.ideal_inner_loop;
    traces.push_back(nhms::RunClosedLoop(*plant, *node, loop));
    summaries.push_back(nhms::Summarize(traces.back(), plant->parameters().u_max));
  }

  if (!options.plot_dir.empty()) std::filesystem::create_directories(options.plot_dir);
  if (!options.csv_path.empty()) nhms::WriteTraceCsv(options.csv_path, traces);
  if (!options.plot_dir.empty()) {
    const std::string csv = options.csv_path.empty()
                                ? (std::filesystem::path(options.plot_dir) / "trace.csv").string()
                                : options.csv_path;
    if (options.csv_path.empty()) nhms::WriteTraceCsv(csv, traces);
    nhms::PlotFigures(csv, options.plot_dir);
  }
  if (options.json) {
    std::cout << nhms::ToJson(options.scenario, summaries).dump() << "\n";
  } else {
    PrintTable(summaries);
  }
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-run", [&] {
    Options options;
    options.model_path = nhms::ProjectFile("models/nhms.xml");
    CLI::App app{"nhms-run: a whole experiment, plant and controller in closed loop"};
    app.add_option("--scenario", options.scenario, "paper | setpoint")->capture_default_str();
    app.add_option("--controller", options.controllers,
                   "casc-lugre | casc | pi | all (repeatable; default all)");
    app.add_option("--transport", options.transport, "inproc | lcm")
        ->check(CLI::IsMember({"inproc", "lcm"}))
        ->capture_default_str();
    app.add_flag("--ideal-inner-loop", options.ideal_inner_loop,
                 "the plant's load pressure follows the desired one (valve and chambers bypassed)");
    app.add_flag("--json", options.json, "print the JSON summary on stdout, nothing else");
    app.add_option("--duration", options.duration_s, "s (default: the scenario's)");
    app.add_option("--model", options.model_path, "MJCF model")->capture_default_str();
    app.add_option("--config", options.config_path, "controller YAML (default config/controllers.yaml)");
    app.add_option("--csv", options.csv_path, "write the traces as CSV");
    app.add_option("--plot", options.plot_dir, "write PNG figures into this folder");
    nhms::ParseCommandLine(app, argc, argv);
    return Run(options);
  });
}
