// nhms-sweep: many runs at once (docs/interfaces.md): plant variations x controllers x scenarios from
// a YAML spec, on all cores or on Dask's distributed scheduler; one row per run in CSV and JSON
// lines, heatmaps of the grid. `--run-case JSON` is one run, its row on stdout: what each task of
// the Dask engine calls.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "nhms/control/controller_config.h"
#include "nhms/core/errors.h"
#include "nhms/core/program.h"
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
  const nhms::ControllerConfig config = nhms::LoadControllerConfig(run.controller_config_path);
  std::cout << nhms::ToJson(nhms::RunSweepRun(run, config)).dump() << "\n";
  return nhms::kExitOk;
}

int Sweep(const Options& options) {
  const nhms::SweepSpec spec = nhms::LoadSweepSpec(options.spec_path);
  const nhms::ControllerConfig config = nhms::LoadControllerConfig(spec.controller_config_path);
  const std::vector<nhms::SweepRun> runs = nhms::PlanRuns(spec, options.duration_s);
  const int jobs = options.jobs > 0 ? options.jobs
                                    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // Checked before the runs, so a typo costs no sweep.
  if (!options.plot_dir.empty() && spec.grid.size() < 2) {
    throw nhms::InputError("--plot: " + spec.source + " has no grid of two or more parameters");
  }
  std::vector<nhms::SweepRow> rows;
  if (options.engine == "dask") {
    rows = nhms::RunOnDask(runs, {options.scheduler, jobs, OwnBinary()});
  } else {
    rows = nhms::RunLocally(runs, config, jobs);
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
    app.add_option("--duration", options.duration_s, "s per run (default: the spec's, else the "
                                                     "scenario's)")
        ->check(CLI::PositiveNumber);
    app.add_option("--engine", options.engine, "local (threads) | dask (distributed scheduler)")
        ->check(CLI::IsMember({"local", "dask"}))
        ->capture_default_str();
    app.add_option("--scheduler", options.scheduler,
                   "--engine dask: scheduler address, e.g. tcp://host:8786 (default: a local "
                   "cluster of --jobs workers)");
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
