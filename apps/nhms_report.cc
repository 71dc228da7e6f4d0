// nhms-report: the figures of merit, trace CSV and figures of the closed-loop runs in an LCM
// event log, written by nhms-run --log or by the stock lcm-logger (docs/interfaces.md).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/figures/output_paths.h"
#include "nhms/figures/run_report.h"
#include "nhms/figures/run_summary.h"
#include "nhms/transport/event_log_reader.h"
#include "nhms/monitor/log_traces.h"
#include "nhms/transport/channel_names.h"

namespace {

struct Options {
  std::string log_path;
  std::string prefix = nhms::kDefaultChannelPrefix;
  std::string scenario = nhms::kPaperScenario;
  std::string windows = "0-9,9-11";
  bool json = false;
  std::string csv_path;
  std::string plot_dir;
};

// A run's JSON as ToJson has it, plus whether the log holds it to its end. In a run the log cut
// short, a window without samples (the log stopped before it) is null, never zeros.
void MarkCompleteness(nlohmann::ordered_json& run, const nhms::RunSummary& summary,
                      bool complete) {
  run["complete"] = complete;
  if (complete) return;
  for (const auto& [window, metrics] : summary.windows) {
    if (metrics.samples == 0) run["windows"][window.label] = nullptr;
  }
}

// The prefixes of the experiments in the log: those of its channels that end in SENSOR.
std::set<std::string> ExperimentPrefixes(const std::string& path) {
  const std::string suffix = "SENSOR";
  std::set<std::string> prefixes;
  nhms::ReadEventLog(path, [&](const nhms::LoggedEvent& event) {
    const std::string& c = event.channel;
    const bool sensor = c.size() >= suffix.size() &&
                        c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (sensor) prefixes.insert(c.substr(0, c.size() - suffix.size()));
  });
  return prefixes;
}

// --channel-prefix, or the one experiment the log holds (nhms-run --transport lcm names its
// channels NHMS_RUN<pid>_*); several are listed and refused.
std::string ChooseChannelPrefix(const Options& options, bool prefix_given) {
  if (prefix_given) return options.prefix;
  const std::set<std::string> prefixes = ExperimentPrefixes(options.log_path);
  if (prefixes.size() <= 1) return prefixes.empty() ? options.prefix : *prefixes.begin();
  std::string list;
  for (const std::string& p : prefixes) list += (list.empty() ? "" : ", ") + p;
  throw nhms::InputError(options.log_path + ": holds several experiments (channel prefixes " +
                         list + "): choose one with --channel-prefix");
}

int Run(const Options& options, bool prefix_given) {
  if (!options.plot_dir.empty()) nhms::PrepareOutputDirectory("--plot", options.plot_dir);
  const nhms::ChannelNames channels(ChooseChannelPrefix(options, prefix_given));
  const nhms::LogTraces log = nhms::ReadLogTraces(options.log_path, channels);
  if (log.lost_bytes > 0) {
    std::fprintf(stderr,
                 "nhms-report: warning: %s: truncated: the last %lld bytes, from byte %lld, are "
                 "an event cut off; read the %lld intact events before it\n",
                 options.log_path.c_str(), static_cast<long long>(log.lost_bytes),
                 static_cast<long long>(log.intact_bytes), static_cast<long long>(log.events));
  }
  const std::vector<nhms::TimeWindow> windows = nhms::ParseTimeWindows(options.windows, "--windows");

  std::vector<nhms::RunSummary> summaries;
  for (std::size_t i = 0; i < log.traces.size(); ++i) {
    const nhms::RunTrace& trace = log.traces[i];
    // The valve's limit the run had, from its sim's status: saturation judged as the run did.
    if (trace.u_max <= 0) {
      throw nhms::InputError(options.log_path + ": run " + std::to_string(i + 1) + " (" +
                             trace.controller + ") has no sim status in the log, so its valve "
                             "range u_max is unknown");
    }
    summaries.push_back(nhms::Summarize(trace, trace.u_max, windows));
    if (!log.complete[i]) {
      std::fprintf(stderr,
                   "nhms-report: warning: %s: run %zu (%s) is incomplete: the log ends at t = %.3f "
                   "s, before its sim's final status; windows after that have no samples (null "
                   "in --json)\n",
                   options.log_path.c_str(), i + 1, trace.controller.c_str(),
                   trace.samples.back().sensor.t);
    }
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
    nlohmann::ordered_json json = nhms::ToJson(options.scenario, summaries);
    for (std::size_t i = 0; i < summaries.size(); ++i) {
      MarkCompleteness(json["runs"][i], summaries[i], log.complete[i]);
    }
    std::cout << json.dump() << "\n";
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
    CLI::App app{"nhms-report: figures of merit, CSV and figures of the runs in an LCM log"};
    app.add_option("LOG", options.log_path, "LCM event log (nhms-run --log, lcm-logger)")
        ->required();
    app.add_option("--channel-prefix", options.prefix,
                   "channels of the experiment (default: the log's one experiment, else NHMS_)")
        ->capture_default_str();
    app.add_option("--scenario", options.scenario, "scenario label of the JSON summary")
        ->capture_default_str();
    app.add_option("--windows", options.windows,
                   "figure-of-merit windows A-B in s, comma-separated (a log does not say its "
                   "scenario: give the whole run's, e.g. 0-10, for a CSV scenario)")
        ->capture_default_str();
    app.add_flag("--json", options.json, "print the JSON summary on stdout, nothing else");
    app.add_option("--csv", options.csv_path, "write the traces as CSV");
    app.add_option("--plot", options.plot_dir, "write PNG figures into this folder");
    nhms::ParseCommandLine(app, argc, argv);
    return Run(options, app.count("--channel-prefix") > 0);
  });
}
