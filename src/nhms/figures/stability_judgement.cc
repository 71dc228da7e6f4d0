#include "nhms/figures/stability_judgement.h"

#include <algorithm>
#include <cmath>

#include "nhms/core/message_text.h"
#include "nhms/core/microseconds.h"
#include "nhms/core/sensor_fields.h"

namespace nhms {
namespace {

bool IsFinite(const TraceSample& s) {
  const SensorSample& m = s.sensor;
  const ControllerState& c = s.controller;
  bool finite = std::isfinite(c.u) && std::isfinite(c.p_l_desired) && std::isfinite(c.reference.y);
  ForEachSensorQuantity(
      [&](const char* /*name*/, double x) { finite = finite && std::isfinite(x); }, m);
  return finite;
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

std::string Mm(double metres) { return FormatNumber(metres * 1e3, 3) + " mm"; }

// The samples [first, last] of one hold, judged over those from `judged.begin_s` on.
HoldJudgement JudgeHold(const RunTrace& trace, std::size_t first, std::size_t last, double period,
                        double u_max) {
  HoldJudgement h;
  h.hold = {RoundedToMicroseconds(trace.samples[first].sensor.t),
            RoundedToMicroseconds(trace.samples[last].sensor.t + period)};
  h.judged = {RoundedToMicroseconds(h.hold.end_s - StabilityRule::kJudged), h.hold.end_s};
  h.y_r = trace.samples[last].controller.reference.y;
  Swing e, u, p_l_desired;
  for (std::size_t k = first; k <= last; ++k) {
    const TraceSample& s = trace.samples[k];
    if (Microseconds(s.sensor.t) < Microseconds(h.judged.begin_s)) continue;
    h.max_error = std::max(h.max_error, std::fabs(s.tracking_error()));
    e.Add(s.tracking_error());
    if (!trace.ideal_inner_loop && std::fabs(s.controller.u) >= u_max) ++h.saturated_samples;
    u.Add(s.controller.u);
    p_l_desired.Add(s.controller.p_l_desired);
  }
  h.error_swing = e.value();
  h.u_swing = u.value();
  h.p_l_desired_swing = p_l_desired.value();
  if (h.error_swing > StabilityRule::kMaxErrorSwing) {
    h.failed = "e swings " + Mm(h.error_swing) + " > " + Mm(StabilityRule::kMaxErrorSwing);
  } else if (trace.ideal_inner_loop) {
    if (h.p_l_desired_swing > StabilityRule::kMaxPressureSwing) {
      h.failed = "p_Ld swings " + FormatNumber(h.p_l_desired_swing / 1e5, 3) + " bar > " +
                 FormatNumber(StabilityRule::kMaxPressureSwing / 1e5, 3) + " bar";
    }
  } else if (h.saturated_samples > 0) {
    h.failed = std::to_string(h.saturated_samples) + " samples with |u| >= u_max";
  } else if (h.u_swing > StabilityRule::kMaxVoltageSwing) {
    h.failed = "u swings " + FormatNumber(h.u_swing, 3) + " V > " +
               FormatNumber(StabilityRule::kMaxVoltageSwing, 3) + " V";
  }
  h.settled = h.failed.empty();
  return h;
}

}  // namespace

StabilityJudgement JudgeStability(const RunTrace& trace, double u_max) {
  StabilityJudgement j;
  const std::vector<TraceSample>& samples = trace.samples;
  if (samples.size() < 2) {
    j.reason = "too short to judge: " + std::to_string(samples.size()) + " sample(s)";
    return j;
  }
  const double period = samples[1].sensor.t - samples[0].sensor.t;

  long saturated = 0, stretch = 0, longest = 0;
  const TraceSample* non_finite = nullptr;
  for (const TraceSample& s : samples) {
    if (non_finite == nullptr && !IsFinite(s)) non_finite = &s;
    const bool at_limit = !trace.ideal_inner_loop && std::fabs(s.controller.u) >= u_max;
    saturated += at_limit;
    stretch = at_limit ? stretch + 1 : 0;
    longest = std::max(longest, stretch);
  }
  j.saturated_share = static_cast<double>(saturated) / static_cast<double>(samples.size());
  j.longest_saturation_s = RoundedToMicroseconds(static_cast<double>(longest) * period);

  // The holds: maximal runs of samples with |dy_r| <= kHoldRate, judged if long enough.
  const double shortest = StabilityRule::kSettling + StabilityRule::kJudged;
  for (std::size_t k = 0; k < samples.size();) {
    if (!(std::fabs(samples[k].controller.reference.dy) <= StabilityRule::kHoldRate)) {
      ++k;
      continue;
    }
    std::size_t last = k;
    while (last + 1 < samples.size() &&
           std::fabs(samples[last + 1].controller.reference.dy) <= StabilityRule::kHoldRate) {
      ++last;
    }
    const double length = samples[last].sensor.t + period - samples[k].sensor.t;
    if (Microseconds(length) >= Microseconds(shortest)) {
      j.holds.push_back(JudgeHold(trace, k, last, period, u_max));
    }
    k = last + 1;
  }

  if (non_finite != nullptr) {
    j.stable = false;
    j.reason = "not finite at t = " + FormatNumber(non_finite->sensor.t, 9) + " s";
    return j;
  }
  if (j.holds.empty()) {
    const TimeSpan run{samples.front().sensor.t, samples.back().sensor.t + period};
    j.reason = "not judged: the reference holds for no stretch of " + FormatNumber(shortest, 3) +
               " s (" + FormatNumber(StabilityRule::kSettling, 3) + " s to settle, the last " +
               FormatNumber(StabilityRule::kJudged, 3) + " s judged) in the run's t = " +
               SpanLabel({RoundedToMicroseconds(run.begin_s), RoundedToMicroseconds(run.end_s)}) +
               " s";
    return j;
  }
  for (const HoldJudgement& h : j.holds) {
    if (h.settled) continue;
    j.stable = false;
    j.reason = "the hold at t = " + SpanLabel(h.hold) + " s (y_r " + Mm(h.y_r) +
               ") did not settle: " + h.failed + " over its last " +
               FormatNumber(StabilityRule::kJudged, 3) + " s";
    return j;
  }
  j.stable = true;
  return j;
}

}  // namespace nhms
