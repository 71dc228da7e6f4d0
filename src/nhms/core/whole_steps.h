#pragma once
// "A whole number of timesteps": the one test every period and duration of a run passes before
// MuJoCo steps it (the plant, the sim node, the open loop, nhms-run's checks).

#include <cmath>
#include <optional>

namespace nhms {

// How many steps of step_s make duration_s, when that is a whole number to within 1e-6 of a step
// (the rounding of a period written in decimal); nullopt when it is not, or either is not finite
// or duration_s < 0.
inline std::optional<long long> WholeSteps(double duration_s, double step_s) {
  if (!std::isfinite(duration_s) || !std::isfinite(step_s) || duration_s < 0 || step_s <= 0) {
    return std::nullopt;
  }
  const double n = std::round(duration_s / step_s);
  if (std::abs(n * step_s - duration_s) > 1e-6 * step_s) return std::nullopt;
  return static_cast<long long>(n);
}

}  // namespace nhms
