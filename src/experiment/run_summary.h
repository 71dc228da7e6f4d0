#pragma once
// The figures of merit of a run and the JSON summary of INTERFACES.md.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "control/figures_of_merit.h"
#include "control/op_count.h"
#include "experiment/trace.h"

namespace nhms {

struct RunSummary {
  std::string controller;
  std::string transport;
  bool ideal_inner_loop = false;
  std::vector<std::pair<TimeWindow, WindowMetrics>> windows;
  double u_max_abs = 0;          // V, largest |u| commanded
  double saturated_share = 0;    // share of samples with |u| >= u_max (0 on an ideal inner loop,
                                 // where u reaches no valve)
  bool stable = false;           // finite throughout and |u| < u_max in >= 99 % of samples
  double sim_time_s = 0;
  double wall_time_s = 0;
  double realtime_factor = 0;    // sim time / wall time
  std::optional<OpsPerUpdate> ops_per_update;  // nhms-run --count-ops: averaged over the run
};

// u_max: the valve's input limit, V (saturation is judged against it).
RunSummary Summarize(const RunTrace& trace, double u_max);

nlohmann::ordered_json ToJson(const std::string& scenario, const std::vector<RunSummary>& runs);

}  // namespace nhms
