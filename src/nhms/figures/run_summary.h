#pragma once
// The figures of merit of a run and the JSON summary of docs/interfaces.md.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "nhms/control/figures_of_merit.h"
#include "nhms/control/op_count.h"
#include "nhms/experiment/trace.h"
#include "nhms/figures/stability_judgement.h"

namespace nhms {

struct RunSummary {
  std::string controller;
  std::string transport;
  bool ideal_inner_loop = false;
  std::optional<TimeSpan> span;  // the time its samples cover (RunSpan); none: no samples
  WindowResults windows;
  double u_max_abs = 0;             // V, largest |u| commanded
  double saturated_share = 0;       // share of samples with |u| >= u_max (0 on an ideal inner loop,
                                    // where u reaches no valve)
  double longest_saturation_s = 0;  // s, the longest stretch of saturated samples
  // docs/control.md "Stability, as judged" (JudgeStability): none when too short to judge.
  std::optional<bool> stable;
  StabilityJudgement stability;  // the reason and every hold judged
  double sim_time_s = 0;
  double wall_time_s = 0;
  // sim time / wall time; none for a log of a sim that was not realtime (nhms-run --log in
  // process stamps its events with simulation time, a lockstep sim runs as fast as it can).
  std::optional<double> realtime_factor;
  std::optional<OpsPerUpdate> ops_per_update;  // nhms-run --count-ops: averaged over the run
};

// The time a run's samples cover: from its first sample to one period (the first two samples'
// spacing) after its last, to the microsecond. None without samples.
std::optional<TimeSpan> RunSpan(const RunTrace& trace);

// u_max: the valve's input limit, V (saturation is judged against it); windows: where the
// figures of merit are taken.
RunSummary Summarize(const RunTrace& trace, double u_max, const std::vector<TimeWindow>& windows);

// A window the run did not cover wholly is null, never zeros; "span_s" and "covered_s" say what
// the run and each window covered (docs/interfaces.md, nhms-run).
nlohmann::ordered_json ToJson(const std::string& scenario, const std::vector<RunSummary>& runs);

}  // namespace nhms
