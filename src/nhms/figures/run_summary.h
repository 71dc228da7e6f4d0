#pragma once
// The figures of merit of a run and the JSON summary of docs/interfaces.md.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "nhms/control/figures_of_merit.h"
#include "nhms/control/op_count.h"
#include "nhms/experiment/trace.h"

namespace nhms {

struct RunSummary {
  std::string controller;
  std::string transport;
  bool ideal_inner_loop = false;
  std::vector<std::pair<TimeWindow, WindowMetrics>> windows;
  double u_max_abs = 0;          // V, largest |u| commanded
  double saturated_share = 0;    // share of samples with |u| >= u_max (0 on an ideal inner loop,
                                 // where u reaches no valve)
  bool stable = false;           // docs/control.md "Stability, as judged": see StabilityTail
  double sim_time_s = 0;
  double wall_time_s = 0;
  double realtime_factor = 0;    // sim time / wall time
  std::optional<OpsPerUpdate> ops_per_update;  // nhms-run --count-ops: averaged over the run
};

// The tail of the run over which `stable` is judged, and its bounds (docs/control.md): every state
// finite throughout and, over the last 0.5 s, max |e| <= 1 mm, peak-to-peak u <= 1 V and
// |u| < u_max at every sample. On an ideal inner loop u reaches no valve: its tail is judged on
// |e| and on the desired load pressure being steady instead, peak-to-peak p_Ld <= 1 bar (its
// force, A * 1 bar = 95 N, would move the load's 65 kN/m spring 1.5 mm: a settled loop stays
// far below, one that limit-cycles within 1 mm of error swings it by tens of bar).
struct StabilityTail {
  static constexpr double kDuration = 0.5;           // s, the last of the run
  static constexpr double kMaxError = 1e-3;          // m, max |e|
  static constexpr double kMaxVoltageSwing = 1.0;    // V, peak-to-peak u
  static constexpr double kMaxPressureSwing = 1e5;   // Pa, peak-to-peak p_Ld (ideal inner loop)
};

// u_max: the valve's input limit, V (saturation is judged against it); windows: where the
// figures of merit are taken.
RunSummary Summarize(const RunTrace& trace, double u_max, const std::vector<TimeWindow>& windows);

// A window without samples is null, never zeros.
nlohmann::ordered_json ToJson(const std::string& scenario, const std::vector<RunSummary>& runs);

}  // namespace nhms
