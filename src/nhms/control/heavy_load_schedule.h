#pragma once
// casc-ff's L2 raised on a load heavier than the controller's model (docs/control.md "A heavy
// load"): on a heavy load the outer loop's estimates cannot raise its gain (rho_hat stops at its
// box's face near the model's M/A), and the error it leaves is the slow second step's; from the
// mass estimate (load_mass_estimator.h) L2 rises linearly between two mass ratios. On soft oil
// the pressure loop cannot follow a faster outer loop: `gate` is L1 schedule's share there.

#include <algorithm>

namespace nhms {

struct HeavyLoadSchedule {
  double l2_heavy = 0;         // 1/s, L2 at mass_ratio >= mass_ratio_high
  double mass_ratio_low = 0;   // M_hat / M* up to which L2 is the design's
  double mass_ratio_high = 0;  // ... and from which it is l2_heavy

  // L2 (1/s) for the design's `l2` at the estimate `mass_ratio`, times `gate` in [0, 1].
  double L2(double l2, double mass_ratio, double gate) const {
    const double share =
        std::clamp((mass_ratio - mass_ratio_low) / (mass_ratio_high - mass_ratio_low), 0.0, 1.0);
    return l2 + gate * share * (l2_heavy - l2);
  }
};

}  // namespace nhms
