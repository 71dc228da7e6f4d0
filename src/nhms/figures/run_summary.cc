#include "nhms/figures/run_summary.h"

#include <algorithm>
#include <cmath>

#include "nhms/core/microseconds.h"

namespace nhms {
namespace {

nlohmann::ordered_json SpanJson(const std::optional<TimeSpan>& span) {
  if (!span) return nullptr;
  return nlohmann::ordered_json::array({span->begin_s, span->end_s});
}

}  // namespace

std::optional<TimeSpan> RunSpan(const RunTrace& trace) {
  if (trace.samples.empty()) return std::nullopt;
  const double t0 = trace.samples.front().sensor.t;
  const double period = trace.samples.size() >= 2 ? trace.samples[1].sensor.t - t0 : 0.0;
  // n periods, not their float sum.
  return TimeSpan{RoundedToMicroseconds(t0),
                  RoundedToMicroseconds(trace.samples.back().sensor.t + period)};
}

RunSummary Summarize(const RunTrace& trace, double u_max, const std::vector<TimeWindow>& windows) {
  RunSummary summary;
  summary.controller = trace.controller;
  summary.transport = trace.transport;
  summary.ideal_inner_loop = trace.ideal_inner_loop;
  summary.wall_time_s = trace.wall_time_s;
  summary.span = RunSpan(trace);

  FiguresOfMerit merit(windows);
  for (const TraceSample& s : trace.samples) {
    merit.Add(s.sensor.t, s.tracking_error());
    summary.u_max_abs = std::fmax(summary.u_max_abs, std::fabs(s.controller.u));
  }
  summary.windows = merit.Result(summary.span);
  summary.stability = JudgeStability(trace, u_max);
  summary.stable = summary.stability.stable;
  summary.saturated_share = summary.stability.saturated_share;
  summary.longest_saturation_s = summary.stability.longest_saturation_s;
  if (summary.span) {
    // n periods, to the microsecond (the resolution of utime), not their float sum.
    summary.sim_time_s = RoundedToMicroseconds(summary.span->end_s - summary.span->begin_s);
  }
  const bool not_realtime_log = trace.transport == "log" && trace.sim_mode != "realtime";
  if (summary.wall_time_s > 0 && !not_realtime_log) {
    summary.realtime_factor = summary.sim_time_s / summary.wall_time_s;
  }
  return summary;
}

namespace {

nlohmann::ordered_json OptionalJson(const std::optional<double>& x) {
  return x ? nlohmann::ordered_json(*x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json StableJson(const std::optional<bool>& stable) {
  return stable ? nlohmann::ordered_json(*stable) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json StabilityJson(const StabilityJudgement& j) {
  nlohmann::ordered_json holds = nlohmann::ordered_json::array();
  for (const HoldJudgement& h : j.holds) {
    holds.push_back({{"hold_s", SpanJson(h.hold)},
                     {"judged_s", SpanJson(h.judged)},
                     {"y_r", h.y_r},
                     {"max_error", h.max_error},
                     {"error_swing", h.error_swing},
                     {"u_swing", h.u_swing},
                     {"p_l_desired_swing", h.p_l_desired_swing},
                     {"saturated_samples", h.saturated_samples},
                     {"settled", h.settled},
                     {"failed", h.failed}});
  }
  return {{"reason", j.reason}, {"holds", holds}};
}

nlohmann::ordered_json WindowsJson(const WindowResults& windows) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [window, m] : windows) {
    if (m.computed) {
      out[window.label] = {{"mpa", m.mpa}, {"apa", m.apa}, {"rms", m.rms}, {"max", m.max}};
    } else {
      out[window.label] = nullptr;
    }
  }
  return out;
}

nlohmann::ordered_json CoveredJson(const WindowResults& windows) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [window, m] : windows) out[window.label] = SpanJson(m.covered);
  return out;
}

}  // namespace

nlohmann::ordered_json ToJson(const std::string& scenario, const std::vector<RunSummary>& runs) {
  nlohmann::ordered_json out;
  out["scenario"] = scenario;
  out["runs"] = nlohmann::ordered_json::array();
  for (const RunSummary& r : runs) {
    nlohmann::ordered_json run = {{"controller", r.controller},
                                  {"transport", r.transport},
                                  {"ideal_inner_loop", r.ideal_inner_loop},
                                  {"span_s", SpanJson(r.span)},
                                  {"windows", WindowsJson(r.windows)},
                                  {"covered_s", CoveredJson(r.windows)},
                                  {"u_max_abs", r.u_max_abs},
                                  {"saturated_share", r.saturated_share},
                                  {"longest_saturation_s", r.longest_saturation_s},
                                  {"stable", StableJson(r.stable)},
                                  {"stability", StabilityJson(r.stability)},
                                  {"sim_time_s", r.sim_time_s},
                                  {"wall_time_s", r.wall_time_s},
                                  {"realtime_factor", OptionalJson(r.realtime_factor)}};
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
