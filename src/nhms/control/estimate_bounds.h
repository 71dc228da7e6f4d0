#pragma once
// Boxes that keep adaptive estimates physical (docs/control.md "Adaptation as built").
//
// With a diagonal adaptation gain, clamping each Euler-advanced estimate to its interval is the
// projection onto the box in the Gamma^-1-weighted norm that the Lyapunov function uses. For a
// true parameter inside the box that projection never moves the estimate away from it
// (Ioannou and Sun 1996, sec. 4.4; Krstic, Kanellakopoulos and Kokotovic 1995, sec. E.2), so
// the projected update never makes V larger than the unprojected one.

#include <algorithm>
#include <limits>

namespace nhms {

struct Interval {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();

  double Project(double x) const { return std::clamp(x, lower, upper); }
  bool Contains(double x) const { return lower <= x && x <= upper; }
};

// The box of every estimate of the backstepping outer loop (SI, as the estimates), and where
// the adaptation pauses. Unbounded by default; config/controllers.yaml sets physical priors.
struct EstimateBounds {
  Interval theta[2];  // theta_hat = [-k/M (1/s^2), -(d + sigma_1 + sigma_2)/M (1/s)]
  Interval rho;       // M/A, kg/m^2; its lower bound must be > 0 (p_Ld = rho_hat (...))
  Interval beta0;     // sigma_0/M, 1/s^2
  Interval beta1;     // sigma_1/M, 1/s
  Interval bias;      // F_bias/M, m/s^2
  // |y| beyond which the estimates are frozen (the load near an end stop), m.
  double adaptation_stroke = std::numeric_limits<double>::infinity();
  // |z1| within which the bias holds, m: a dead zone, so that it does not integrate the small
  // error in which the Stribeck friction makes the loop hunt.
  double bias_dead_zone = 0;
};

}  // namespace nhms
