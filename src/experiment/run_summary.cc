#include "experiment/run_summary.h"

#include <cmath>

namespace nhms {
namespace {

// Stability as CONTROL.md's issue defines it: no state left the finite numbers, and the valve
// was not driven into its limit for more than 1 % of the time.
constexpr double kMaxSaturatedShare = 0.01;

bool IsFinite(const TraceSample& s) {
  const SensorSample& m = s.sensor;
  const ControllerState& c = s.controller;
  return std::isfinite(m.y) && std::isfinite(m.v) && std::isfinite(m.p_a) && std::isfinite(m.p_b) &&
         std::isfinite(c.u) && std::isfinite(c.p_l_desired) && std::isfinite(c.reference.y);
}

}  // namespace

RunSummary Summarize(const RunTrace& trace, double u_max) {
  RunSummary summary;
  summary.controller = trace.controller;
  summary.transport = trace.transport;
  summary.ideal_inner_loop = trace.ideal_inner_loop;
  summary.wall_time_s = trace.wall_time_s;

  FiguresOfMerit merit(PaperWindows());
  bool finite = true;
  long saturated = 0;
  for (const TraceSample& s : trace.samples) {
    finite = finite && IsFinite(s);
    merit.Add(s.sensor.t, s.tracking_error());
    const double u_abs = std::fabs(s.controller.u);
    summary.u_max_abs = std::fmax(summary.u_max_abs, u_abs);
    if (!trace.ideal_inner_loop && u_abs >= u_max) ++saturated;  // ideal: u reaches no valve
  }
  const auto n = static_cast<double>(trace.samples.size());
  summary.windows = merit.Result();
  summary.saturated_share = n > 0 ? saturated / n : 0.0;
  summary.stable = finite && !trace.samples.empty() && summary.saturated_share <= kMaxSaturatedShare;
  if (trace.samples.size() >= 2) {
    const double period = trace.samples[1].sensor.t - trace.samples[0].sensor.t;
    // Rounded to the microsecond (the resolution of utime): n periods, not their float sum.
    summary.sim_time_s =
        std::round((trace.samples.back().sensor.t - trace.samples.front().sensor.t + period) * 1e6) /
        1e6;
  }
  summary.realtime_factor = summary.wall_time_s > 0 ? summary.sim_time_s / summary.wall_time_s : 0.0;
  return summary;
}

nlohmann::ordered_json ToJson(const std::string& scenario, const std::vector<RunSummary>& runs) {
  nlohmann::ordered_json out;
  out["scenario"] = scenario;
  out["runs"] = nlohmann::ordered_json::array();
  for (const RunSummary& r : runs) {
    nlohmann::ordered_json windows = nlohmann::ordered_json::object();
    for (const auto& [window, m] : r.windows) {
      windows[window.label] = {{"mpa", m.mpa}, {"apa", m.apa}, {"rms", m.rms}, {"max", m.max}};
    }
    nlohmann::ordered_json run = {{"controller", r.controller},
                           {"transport", r.transport},
                           {"ideal_inner_loop", r.ideal_inner_loop},
                           {"windows", windows},
                           {"u_max_abs", r.u_max_abs},
                           {"saturated_share", r.saturated_share},
                           {"stable", r.stable},
                           {"sim_time_s", r.sim_time_s},
                           {"wall_time_s", r.wall_time_s},
                           {"realtime_factor", r.realtime_factor}};
    if (r.ops_per_update) {
      run["ops_per_update"] = {{"mul_div", r.ops_per_update->mul_div},
                               {"add_sub", r.ops_per_update->add_sub},
                               {"functions", r.ops_per_update->functions}};
    }
    out["runs"].push_back(run);
  }
  return out;
}

}  // namespace nhms
