#pragma once
// Gain and phase margins of a sampled loop from its open-loop frequency response L(exp(j w T)),
// searched on [w_min, pi / T] (the Nyquist frequency included: there L is real).

#include <complex>
#include <functional>
#include <limits>

namespace nhms {

struct LoopMargins {
  // |L| = 1: the lowest such frequency, rad/s, and 180 deg + arg L there (NaN: no crossover).
  double gain_crossover = std::numeric_limits<double>::quiet_NaN();
  double phase_margin_deg = std::numeric_limits<double>::quiet_NaN();
  // arg L = -180 deg: of the frequencies where it is, rad/s, the one where |L| is nearest 1, and
  // 1 / |L| there (below 1: the loop is unstable; infinite: no such frequency).
  double phase_crossover = std::numeric_limits<double>::quiet_NaN();
  double gain_margin = std::numeric_limits<double>::infinity();
};

LoopMargins MarginsOf(const std::function<std::complex<double>(double)>& open_loop,
                      double omega_min, double nyquist);

}  // namespace nhms
