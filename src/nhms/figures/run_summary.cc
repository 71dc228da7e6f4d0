#include "nhms/figures/run_summary.h"

#include <algorithm>
#include <cmath>

namespace nhms {
namespace {

bool IsFinite(const TraceSample& s) {
  const SensorSample& m = s.sensor;
  const ControllerState& c = s.controller;
  return std::isfinite(m.y) && std::isfinite(m.v) && std::isfinite(m.p_a) && std::isfinite(m.p_b) &&
         std::isfinite(c.u) && std::isfinite(c.p_l_desired) && std::isfinite(c.reference.y);
}

// Peak-to-peak of a signal over a run of samples.
class Swing {
 public:
  void Add(double x) {
    low_ = std::min(low_, x);
    high_ = std::max(high_, x);
  }
  double value() const { return high_ >= low_ ? high_ - low_ : 0.0; }

 private:
  double low_ = HUGE_VAL, high_ = -HUGE_VAL;
};

// docs/control.md "Stability, as judged", over the samples from `tail_begin` on (see StabilityTail).
bool SettledInTail(const RunTrace& trace, std::size_t tail_begin, double u_max) {
  double max_error = 0;
  bool saturated = false;
  Swing u, p_l_desired;
  for (std::size_t k = tail_begin; k < trace.samples.size(); ++k) {
    const TraceSample& s = trace.samples[k];
    max_error = std::max(max_error, std::fabs(s.tracking_error()));
    saturated = saturated || std::fabs(s.controller.u) >= u_max;
    u.Add(s.controller.u);
    p_l_desired.Add(s.controller.p_l_desired);
  }
  if (max_error > StabilityTail::kMaxError) return false;
  if (trace.ideal_inner_loop) return p_l_desired.value() <= StabilityTail::kMaxPressureSwing;
  return !saturated && u.value() <= StabilityTail::kMaxVoltageSwing;
}

}  // namespace

RunSummary Summarize(const RunTrace& trace, double u_max, const std::vector<TimeWindow>& windows) {
  RunSummary summary;
  summary.controller = trace.controller;
  summary.transport = trace.transport;
  summary.ideal_inner_loop = trace.ideal_inner_loop;
  summary.wall_time_s = trace.wall_time_s;

  FiguresOfMerit merit(windows);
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
  if (trace.samples.size() >= 2) {
    const double t0 = trace.samples.front().sensor.t;
    const double period = trace.samples[1].sensor.t - t0;
    // Rounded to the microsecond (the resolution of utime): n periods, not their float sum.
    summary.sim_time_s = std::round((trace.samples.back().sensor.t - t0 + period) * 1e6) / 1e6;
    // The tail's samples: t_k >= end - 0.5 s, to the microsecond as the scenario is read.
    const double tail_start = t0 + summary.sim_time_s - StabilityTail::kDuration;
    const auto first_in_tail = std::find_if(
        trace.samples.begin(), trace.samples.end(),
        [&](const TraceSample& s) { return std::round(s.sensor.t * 1e6) >= std::round(tail_start * 1e6); });
    summary.stable = finite && SettledInTail(trace, first_in_tail - trace.samples.begin(), u_max);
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
      if (m.samples == 0) {
        windows[window.label] = nullptr;
      } else {
        windows[window.label] = {{"mpa", m.mpa}, {"apa", m.apa}, {"rms", m.rms}, {"max", m.max}};
      }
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
