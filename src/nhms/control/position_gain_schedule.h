#pragma once
// The outer loop's position gain L1 scheduled on the pressure loop's estimated bulk-modulus
// ratio theta_b (docs/control.md "L1 on the estimated beta"): the chambers' stiffness sets how
// fast the pressure loop can follow p_Ld, so on soft oil the outer loop asks for less.

#include <algorithm>

namespace nhms {

struct PositionGainSchedule {
  double l1_low = 0;           // 1/s, L1 at theta_b <= bulk_ratio_low
  double bulk_ratio_low = 0;   // theta_b up to which L1 is l1_low
  double bulk_ratio_high = 0;  // theta_b from which L1 is the design's; linear in between

  // L1 (1/s) at the estimate `bulk_ratio`, the design's `l1` at and above bulk_ratio_high.
  double L1(double l1, double bulk_ratio) const {
    return l1_low + Share(bulk_ratio) * (l1 - l1_low);
  }
  // How far theta_b is from the soft end to the design's: 0 at bulk_ratio_low, 1 from
  // bulk_ratio_high.
  double Share(double bulk_ratio) const {
    return std::clamp((bulk_ratio - bulk_ratio_low) / (bulk_ratio_high - bulk_ratio_low), 0.0, 1.0);
  }
};

}  // namespace nhms
