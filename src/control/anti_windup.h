#pragma once
// Anti-windup by conditional integration, shared by the PID and PI loops: the integral takes
// its increment unless that drives the output u = fixed + integral past +-u_max; then it goes
// only as far as the limit, and never backs off because of it.

#include <algorithm>

namespace nhms {

inline double IntegrateWithinLimit(double integral, double increment, double fixed, double u_max) {
  const double next = integral + increment;
  if (increment > 0 && fixed + next > u_max) return std::max(integral, u_max - fixed);
  if (increment < 0 && fixed + next < -u_max) return std::min(integral, -u_max - fixed);
  return next;
}

}  // namespace nhms
