// nhms-report: the figures of merit, trace CSV and figures of the closed-loop runs in an LCM
// event log, written by nhms-run --log or by the stock lcm-logger (INTERFACES.md).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/program.h"
#include "core/project_files.h"
#include "experiment/run_report.h"
#include "experiment/run_summary.h"
#include "monitor/log_traces.h"
#include "plant/plant.h"
#include "transport/channel_names.h"

namespace {

struct Options {
  std::string log_path;
  std::string prefix = nhms::kDefaultChannelPrefix;
  std::string scenario = "paper";
  std::string windows = "0-9,9-11";
  std::string model_path;
  bool json = false;
  std::string csv_path;
  std::string plot_dir;
};

int Run(const Options& options) {
  const nhms::ChannelNames channels(options.prefix);
  const nhms::LogTraces log = nhms::ReadLogTraces(options.log_path, channels);
  // The valve's limit, to judge saturation and stability as the run itself did.
  const double u_max = nhms::Plant::FromFile(options.model_path)->parameters().u_max;
  const std::vector<nhms::TimeWindow> windows = nhms::ParseTimeWindows(options.windows, "--windows");

  std::vector<nhms::RunSummary> summaries;
  for (std::size_t i = 0; i < log.traces.size(); ++i) {
    const nhms::RunTrace& trace = log.traces[i];
    summaries.push_back(nhms::Summarize(trace, u_max, windows));
    if (log.missing_periods[i] > 0) {
      std::fprintf(stderr,
                   "nhms-report: warning: %s: run %zu (%s) misses %lld of its %lld periods: the "
                   "recorder lost messages; its figures are over the periods it has\n",
                   options.log_path.c_str(), i + 1, trace.controller.c_str(),
                   static_cast<long long>(log.missing_periods[i]),
                   static_cast<long long>(log.missing_periods[i] +
                                          static_cast<std::int64_t>(trace.samples.size())));
    }
  }
  nhms::WriteTraceOutputs(log.traces, options.csv_path, options.plot_dir);
  if (options.json) {
    std::cout << nhms::ToJson(options.scenario, summaries).dump() << "\n";
    return nhms::kExitOk;
  }
  std::printf("%s: %lld events, %zu run(s); %lld sensor and %lld controller-state messages "
              "(%lld repeats), %lld unpaired\n",
              options.log_path.c_str(), static_cast<long long>(log.events), log.traces.size(),
              static_cast<long long>(log.assembled.sensors),
              static_cast<long long>(log.assembled.controller_states),
              static_cast<long long>(log.assembled.duplicates),
              static_cast<long long>(log.unpaired));
  std::fputs(nhms::FormatSummaryTable(summaries).c_str(), stdout);
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-report", [&] {
    Options options;
    options.model_path = nhms::ProjectFile("models/nhms.xml");
    CLI::App app{"nhms-report: figures of merit, CSV and figures of the runs in an LCM log"};
    app.add_option("LOG", options.log_path, "LCM event log (nhms-run --log, lcm-logger)")
        ->required();
    app.add_option("--channel-prefix", options.prefix, "channels of the experiment")
        ->capture_default_str();
    app.add_option("--scenario", options.scenario, "scenario label of the JSON summary")
        ->capture_default_str();
    app.add_option("--model", options.model_path, "MJCF model: the valve limit u_max for the "
                   "stability judgement")->capture_default_str();
    app.add_option("--windows", options.windows,
                   "figure-of-merit windows A-B in s, comma-separated (a log does not say its "
                   "scenario: give the whole run's, e.g. 0-10, for a CSV scenario)")
        ->capture_default_str();
    app.add_flag("--json", options.json, "print the JSON summary on stdout, nothing else");
    app.add_option("--csv", options.csv_path, "write the traces as CSV");
    app.add_option("--plot", options.plot_dir, "write PNG figures into this folder");
    nhms::ParseCommandLine(app, argc, argv);
    return Run(options);
  });
}
