#pragma once
// Whether a closed-loop run is stable, as docs/control.md "Stability, as judged" defines it: every
// state finite, and the loop settled at the end of every hold of the reference long enough to
// judge, not only the last. A library function of a trace alone (a run, or a log of one), so that
// nhms-run, nhms-sweep, nhms-report and the tools built on the library judge alike.

#include <optional>
#include <string>
#include <vector>

#include "nhms/control/figures_of_merit.h"
#include "nhms/experiment/trace.h"

namespace nhms {

// The rule's numbers (docs/control.md).
struct StabilityRule {
  // The reference holds while |dy_r| <= this (m/s): about 0.15 s after a 10 mm step the Bessel
  // filter's reference is still to this; a sine or a ramp of the scenarios moves faster at all
  // but isolated samples.
  static constexpr double kHoldRate = 1e-4;
  // A hold is judged when it lasts at least kSettling + kJudged: the loop gets kSettling to settle
  // after the reference is still, then is judged over the hold's last kJudged. A 1 s hold of a
  // step file (or of the paper scenario) is still for about 0.85 s: judged.
  static constexpr double kSettling = 0.3;  // s
  static constexpr double kJudged = 0.5;    // s
  // The error still moving: peak-to-peak e over the judged part. An offset held still (the load
  // stuck on friction short of the reference) is a settled loop: its accuracy is what MPA, APA
  // and the hold's max |e| report.
  static constexpr double kMaxErrorSwing = 1e-3;  // m
  // Sustained oscillation: peak-to-peak u over the judged part (real inner loop), or of p_Ld on
  // an ideal inner loop, where u reaches no valve (A * 1 bar = 95 N would move the load's
  // 65 kN/m spring 1.5 mm: a settled loop stays far below, a limit cycle swings tens of bar).
  static constexpr double kMaxVoltageSwing = 1.0;   // V
  static constexpr double kMaxPressureSwing = 1e5;  // Pa
};

// One hold of the reference and how the loop ended it.
struct HoldJudgement {
  TimeSpan hold;                 // s, first held sample to one period after the last
  TimeSpan judged;               // s, its last StabilityRule::kJudged
  double y_r = 0;                // m, the reference at the hold's end
  double max_error = 0;          // m, max |e| over `judged`
  double error_swing = 0;        // m, peak-to-peak e over `judged`
  double u_swing = 0;            // V, peak-to-peak u over `judged`
  double p_l_desired_swing = 0;  // Pa, peak-to-peak p_Ld over `judged`
  long saturated_samples = 0;    // over `judged`, |u| >= u_max (0 on an ideal inner loop)
  bool settled = false;
  std::string failed;  // what failed ("e swings 2.3 mm > 1 mm"); empty when settled
};

struct StabilityJudgement {
  // true: finite, and every hold judged settled; false: a state not finite, or a hold not
  // settled; none: no hold long enough to judge (never false for a run too short).
  std::optional<bool> stable;
  std::string reason;                // why not stable or not judged; empty when stable
  std::vector<HoldJudgement> holds;  // every hold judged, in time order
  double saturated_share = 0;        // of all samples, |u| >= u_max (0 on an ideal inner loop)
  double longest_saturation_s = 0;   // s, the longest stretch of saturated samples
};

// u_max: the valve's input limit, V.
StabilityJudgement JudgeStability(const RunTrace& trace, double u_max);

}  // namespace nhms
