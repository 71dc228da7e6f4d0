#include "nhms/analysis/loop_margins.h"

#include <cmath>
#include <vector>

namespace nhms {
namespace {

constexpr int kGridPoints = 4000;  // log-spaced
constexpr int kBisections = 60;

// The root of g between a and b (g(a), g(b) of opposite signs), by bisection in log w.
double Bisect(const std::function<double(double)>& g, double a, double b) {
  double ga = g(a);
  for (int i = 0; i < kBisections; ++i) {
    const double mid = std::sqrt(a * b);
    const double gm = g(mid);
    if ((gm < 0) == (ga < 0)) {
      a = mid;
      ga = gm;
    } else {
      b = mid;
    }
  }
  return std::sqrt(a * b);
}

}  // namespace

LoopMargins MarginsOf(const std::function<std::complex<double>(double)>& open_loop,
                      double omega_min, double nyquist) {
  std::vector<double> grid(kGridPoints);
  for (int i = 0; i < kGridPoints; ++i) {
    grid[i] = omega_min * std::pow(nyquist / omega_min, static_cast<double>(i) / (kGridPoints - 1));
  }
  grid.back() = nyquist;
  LoopMargins m;
  const auto excess_gain = [&](double w) { return std::abs(open_loop(w)) - 1; };
  for (int i = 0; i + 1 < kGridPoints; ++i) {
    if ((excess_gain(grid[i]) < 0) != (excess_gain(grid[i + 1]) < 0)) {
      m.gain_crossover = Bisect(excess_gain, grid[i], grid[i + 1]);
      const double margin = 180 + std::arg(open_loop(m.gain_crossover)) * 180 / M_PI;
      m.phase_margin_deg = margin > 180 ? margin - 360 : margin;  // a lag past -180 deg: < 0
      break;
    }
  }
  // arg L = -180 deg where Im L changes sign with Re L < 0, and at the Nyquist frequency, where
  // L is real. Of these, the one where |L| is nearest 1 (in ratio): the margin that matters.
  const auto imaginary = [&](double w) { return open_loop(w).imag(); };
  const auto consider = [&](double w) {
    const std::complex<double> l = open_loop(w);
    if (l.real() >= 0) return;
    const double margin = -1 / l.real();
    if (std::isnan(m.phase_crossover) ||
        std::abs(std::log(margin)) < std::abs(std::log(m.gain_margin))) {
      m.phase_crossover = w;
      m.gain_margin = margin;
    }
  };
  for (int i = 0; i + 1 < kGridPoints; ++i) {
    if ((imaginary(grid[i]) < 0) != (imaginary(grid[i + 1]) < 0)) {
      consider(Bisect(imaginary, grid[i], grid[i + 1]));
    }
  }
  consider(nyquist);
  return m;
}

}  // namespace nhms
