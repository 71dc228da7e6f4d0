// nhms-report: the figures of merit, trace CSV and figures of the closed-loop runs in an LCM
// event log, written by nhms-run --log or by the stock lcm-logger (docs/interfaces.md).

#include <cstdio>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/program.h"
#include "nhms/figures/output_paths.h"
#include "nhms/figures/run_report.h"
#include "nhms/figures/run_summary.h"
#include "nhms/monitor/log_traces.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/event_log_reader.h"

namespace {

struct Options {
  std::string log_path;
  std::string prefix = nhms::kDefaultChannelPrefix;
  std::string scenario = nhms::kPaperScenario;
  std::optional<std::string> windows;  // none: WindowsOf chooses
  bool json = false;
  std::string csv_path;
  std::string plot_dir;
};

// A run's JSON as ToJson has it, plus whether the log holds it to its end.
void MarkCompleteness(nlohmann::ordered_json& run, bool complete) { run["complete"] = complete; }

// --windows as given, else the scenario's own (paper's) where the run covers them, else the whole
// span the log covers (docs/interfaces.md, nhms-report).
std::vector<nhms::TimeWindow> WindowsOf(const Options& options, const nhms::TimeSpan& covered) {
  if (options.windows) return nhms::ParseTimeWindows(*options.windows, "--windows");
  const std::vector<nhms::TimeWindow> own = options.scenario == nhms::kPaperScenario
                                                ? nhms::PaperWindows()
                                                : std::vector<nhms::TimeWindow>{};
  return nhms::DefaultWindows(own, covered);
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
  nhms::CheckTraceOutputs(options.csv_path, options.plot_dir, {{"LOG", options.log_path}});
  const nhms::ChannelNames channels(ChooseChannelPrefix(options, prefix_given));
  const nhms::LogTraces log = nhms::ReadLogTraces(options.log_path, channels);
  if (log.lost_bytes > 0) {
    std::fprintf(stderr,
                 "nhms-report: warning: %s: truncated: the last %lld bytes, from byte %lld, are "
                 "an event cut off; read the %lld intact events before it\n",
                 options.log_path.c_str(), static_cast<long long>(log.lost_bytes),
                 static_cast<long long>(log.intact_bytes), static_cast<long long>(log.events));
  }
  if (log.undecodable > 0) {
    std::fprintf(stderr,
                 "nhms-report: warning: %s: skipped %lld event(s) that do not decode as their "
                 "channel's type, as the live programs did; the first: %s\n",
                 options.log_path.c_str(), static_cast<long long>(log.undecodable),
                 nhms::Printable(log.first_undecodable).c_str());
  }
  if (options.windows) nhms::ParseTimeWindows(*options.windows, "--windows");  // before any run

  std::vector<nhms::RunSummary> summaries;
  for (std::size_t i = 0; i < log.traces.size(); ++i) {
    const nhms::RunTrace& trace = log.traces[i];
    // The valve's limit the run had, from its sim's status: saturation judged as the run did.
    if (trace.u_max <= 0) {
      throw nhms::InputError(options.log_path + ": run " + std::to_string(i + 1) + " (" +
                             trace.controller +
                             ") has no sim status in the log, so its valve "
                             "range u_max is unknown");
    }
    const nhms::TimeSpan covered = *nhms::RunSpan(trace);  // a trace has samples
    summaries.push_back(nhms::Summarize(trace, trace.u_max, WindowsOf(options, covered)));
    const std::string run = "run " + std::to_string(i + 1) + " (" + trace.controller + ")";
    if (!log.complete[i]) {
      std::fprintf(stderr,
                   "nhms-report: warning: %s: %s is incomplete: the log covers t = %s s of it and "
                   "ends before its sim's final status\n",
                   options.log_path.c_str(), run.c_str(), nhms::SpanLabel(covered).c_str());
    }
    for (const auto& [window, metrics] : summaries.back().windows) {
      if (metrics.computed) continue;
      std::fprintf(stderr,
                   "nhms-report: warning: %s: %s: window %s not computed: the log covers %s of "
                   "it (the run: t = %s s)\n",
                   options.log_path.c_str(), run.c_str(), window.label.c_str(),
                   metrics.covered ? (nhms::SpanLabel(*metrics.covered) + " s").c_str() : "none",
                   nhms::SpanLabel(covered).c_str());
    }
    if (log.missing_periods[i] > 0) {
      std::fprintf(stderr,
                   "nhms-report: warning: %s: %s misses %lld of its %lld periods: the "
                   "recorder lost messages; its figures are over the periods it has\n",
                   options.log_path.c_str(), run.c_str(),
                   static_cast<long long>(log.missing_periods[i]),
                   static_cast<long long>(log.missing_periods[i]) +
                       static_cast<long long>(trace.samples.size()));
    }
  }
  nhms::WriteTraceOutputs(log.traces, options.csv_path, options.plot_dir);
  if (options.json) {
    nlohmann::ordered_json json = nhms::ToJson(options.scenario, summaries);
    for (std::size_t i = 0; i < summaries.size(); ++i) {
      MarkCompleteness(json["runs"][i], log.complete[i]);
    }
    std::cout << json.dump() << "\n";
    return nhms::kExitOk;
  }
  std::printf(
      "%s: %lld events, %zu run(s); %lld sensor and %lld controller-state messages "
      "(%lld repeats), %lld unpaired\n",
      options.log_path.c_str(), static_cast<long long>(log.events), log.traces.size(),
      static_cast<long long>(log.assembled.sensors),
      static_cast<long long>(log.assembled.controller_states),
      static_cast<long long>(log.assembled.duplicates), static_cast<long long>(log.unpaired));
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    std::printf("run %zu (%s): t = %s s%s\n", i + 1, summaries[i].controller.c_str(),
                nhms::SpanLabel(*summaries[i].span).c_str(),
                log.complete[i] ? "" : ", incomplete (no final sim status)");
  }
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
    app.add_option("--scenario", options.scenario,
                   "the scenario the log ran: the JSON summary's label; paper: its "
                   "windows")
        ->capture_default_str();
    app.add_option("--windows", options.windows,
                   "figure-of-merit windows A-B in s, comma-separated (default: with --scenario "
                   "paper its 0-9,9-11 where the log covers them, else the whole span it covers)");
    app.add_flag("--json", options.json, "print the JSON summary on stdout, nothing else");
    app.add_option("--csv", options.csv_path, "write the traces as CSV");
    app.add_option("--plot", options.plot_dir, "write PNG figures into this folder");
    nhms::ParseCommandLine(app, argc, argv);
    return Run(options, app.count("--channel-prefix") > 0);
  });
}
