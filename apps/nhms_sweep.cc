// nhms-sweep: many runs at once (docs/interfaces.md): plant variations x controllers x scenarios
// from a YAML spec, on all cores or on Dask's distributed scheduler; one row per run in CSV and
// JSON lines, heatmaps of the grid. `--run-case JSON` is one run, its row on stdout: what each task
// of the Dask engine calls.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "nhms/control/config_overrides.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/figures/output_paths.h"
#include "nhms/monitor/count_progress.h"
#include "nhms/sweep/dask_engine.h"
#include "nhms/sweep/local_engine.h"
#include "nhms/sweep/sweep_outputs.h"
#include "nhms/sweep/sweep_plan.h"
#include "nhms/sweep/sweep_spec.h"

namespace {

struct Options {
  std::string spec_path;
  std::string run_case;
  int jobs = 0;  // 0: every core
  double duration_s = 0;
  std::string engine = "local";
  std::string scheduler;
  std::string csv_path;
  std::string jsonl_path;
  std::string plot_dir;
  std::vector<std::string> overrides;  // --set KEY=VALUE on the spec's controller config
  bool progress = false;               // the progress line also when stderr is no terminal
};

// This program's own path, for the Dask workers to run.
std::string OwnBinary() {
  std::error_code error;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw nhms::RuntimeFault("cannot find the nhms-sweep binary: " + error.message());
  return path.string();
}

int RunCase(const std::string& json) {
  const nhms::SweepRun run = nhms::SweepRunFromJson(json, "--run-case");
  const nhms::ControllerConfig config =
      nhms::LoadControllerConfig(run.controller_config_path, run.config_overrides);
  std::cout << nhms::ToJson(nhms::RunSweepRun(run, config)).dump() << "\n";
  return nhms::kExitOk;
}

// --csv, --jsonl and --plot's files, checked before any run: none is an input (the spec, the
// files it names) or another output.
void CheckOutputs(const Options& options, const nhms::SweepSpec& spec) {
  std::vector<nhms::NamedPath> inputs = {{"spec", options.spec_path},
                                         {"model", spec.model_path},
                                         {"controller_config", spec.controller_config_path}};
  for (const std::string& scenario : spec.scenarios) {
    if (nhms::IsScenarioFile(scenario)) inputs.push_back({"scenarios", scenario});
  }
  std::vector<nhms::NamedPath> outputs;
  for (const nhms::NamedPath& output : {nhms::NamedPath{"--csv", options.csv_path},
                                        nhms::NamedPath{"--jsonl", options.jsonl_path}}) {
    if (output.path.empty()) continue;
    nhms::CheckOutputPath(output, inputs, outputs);
    outputs.push_back(output);
  }
  if (options.plot_dir.empty()) return;
  nhms::PrepareOutputDirectory("--plot", options.plot_dir);
  const std::filesystem::path dir(options.plot_dir);
  if (options.csv_path.empty()) {
    nhms::CheckOutputPath({"--plot", (dir / "sweep.csv").string()}, inputs, outputs);
  }
  nhms::CheckOutputPath({"--plot", (dir / "plot_sweep.log").string()}, inputs, outputs);
}

int Sweep(const Options& options) {
  const nhms::SweepSpec spec = nhms::LoadSweepSpec(options.spec_path);
  const nhms::ControllerConfig config =
      nhms::LoadControllerConfig(spec.controller_config_path, options.overrides);
  const std::vector<nhms::SweepRun> runs =
      nhms::PlanRuns(spec, options.duration_s, options.overrides);
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // Checked before the runs, so a typo costs no sweep.
  if (!options.plot_dir.empty() && spec.grid.size() < 2) {
    throw nhms::InputError("--plot: " + spec.source + " has no grid of two or more parameters");
  }
  CheckOutputs(options, spec);
  std::vector<nhms::SweepRow> rows;
  if (options.engine == "dask") {
    rows = nhms::RunOnDask(runs, {options.scheduler, jobs, OwnBinary()});
  } else {
    nhms::CountProgress progress(stderr, "nhms-sweep", "runs", runs.size(), options.progress);
    rows = nhms::RunLocally(runs, config, jobs, [&] { progress.Done(); });
  }

  if (!options.csv_path.empty()) nhms::WriteSweepCsv(options.csv_path, rows);
  if (!options.jsonl_path.empty()) nhms::WriteSweepJsonl(options.jsonl_path, rows);
  if (!options.plot_dir.empty()) {
    std::string csv = options.csv_path;
    if (csv.empty()) {
      std::filesystem::create_directories(options.plot_dir);
      csv = (std::filesystem::path(options.plot_dir) / "sweep.csv").string();
      nhms::WriteSweepCsv(csv, rows);
    }
    std::vector<std::string> axes;
    for (const nhms::GridAxis& axis : spec.grid) axes.push_back(axis.name);
    nhms::PlotSweepHeatmaps(csv, options.plot_dir, axes);
  }
  std::fputs(nhms::FormatSweepTable(rows).c_str(), stdout);
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-sweep", [&] {
    Options options;
    CLI::App app{"nhms-sweep: plant variations x controllers x scenarios, one row per run"};
    app.add_option("spec", options.spec_path, "sweep spec (YAML; see config/sweeps/)");
    app.add_option("--run-case", options.run_case,
                   "run one case given as JSON and print its JSON row (what Dask's tasks call)");
    app.add_option("--jobs", options.jobs, "runs at once (default: every core)")
        ->check(CLI::PositiveNumber);
    app.add_option("--duration", options.duration_s,
                   "s per run (default: the spec's, else the "
                   "scenario's)")
        ->check(CLI::PositiveNumber);
    app.add_option("--engine", options.engine, "local (threads) | dask (distributed scheduler)")
        ->check(CLI::IsMember({"local", "dask"}))
        ->capture_default_str();
    app.add_option("--scheduler", options.scheduler,
                   "--engine dask: scheduler address, e.g. tcp://host:8786 (default: a local "
                   "cluster of --jobs workers)");
    app.add_option("--set", options.overrides,
                   "KEY=VALUE: change one key of the spec's controller config for every run, e.g. "
                   "--set pi.kp=500 (repeatable; checked like the file)");
    app.add_flag("--progress", options.progress,
                 "--engine local: the progress line (runs done, rate, time left) on stderr also "
                 "when it is not a terminal, a line a second (default: on a terminal only)");
    app.add_option("--csv", options.csv_path, "write one row per run as CSV");
    app.add_option("--jsonl", options.jsonl_path, "write one row per run as JSON lines");
    app.add_option("--plot", options.plot_dir, "write a heatmap PNG per pair of grid parameters");
    nhms::ParseCommandLine(app, argc, argv);
    if (!options.run_case.empty()) {
      if (!options.spec_path.empty()) throw nhms::InputError("give a spec or --run-case, not both");
      return RunCase(options.run_case);
    }
    if (options.spec_path.empty()) throw nhms::InputError("give a sweep spec (or --run-case JSON)");
    if (!options.scheduler.empty() && options.engine != "dask") {
      throw nhms::InputError("--scheduler needs --engine dask");
    }
    return Sweep(options);
  });
}
