#pragma once
// Anti-windup by conditional integration, shared by the PID and PI loops: the integral takes
// its increment unless that drives the output u = fixed + integral past +-u_max; then it goes
// only as far as the limit, and never backs off because of it.

#include <algorithm>

namespace nhms {

// On the controller's scalar S (double, or CountingScalar for the cost count).
template <typename S>
S IntegrateWithinLimit(const S& integral, const S& increment, const S& fixed, double u_max) {
  const S next = integral + increment;
  if (increment > 0.0 && fixed + next > u_max) return std::max<S>(integral, u_max - fixed);
  if (increment < 0.0 && fixed + next < -u_max) return std::min<S>(integral, -u_max - fixed);
  return next;
}

}  // namespace nhms
