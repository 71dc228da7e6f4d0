#include "nhms/excitation/multisine.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> Synthesise(const std::vector<double>& f, const std::vector<double>& phase,
                               int n, double rate) {
  std::vector<double> u(n, 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double w = 2 * kPi * f[i] / rate;
    for (int k = 0; k < n; ++k) u[k] += std::cos(w * k + phase[i]);
  }
  return u;
}

}  // namespace

Multisine MakeMultisine(const MultisineOptions& o) {
  if (!(o.duration_s > 0))
    throw InputError("--duration must be > 0 (got " + std::to_string(o.duration_s) + ")");
  if (!(o.rate_hz > 0)) throw InputError("--rate must be > 0");
  if (!(o.amplitude_v > 0)) throw InputError("--amplitude must be > 0");
  if (!(o.f_high_hz < o.rate_hz / 2)) {
    throw InputError("--band: the upper frequency must be below half the rate (" +
                     std::to_string(o.rate_hz / 2) + " Hz)");
  }
  if (!(o.crest_factor >= 1)) throw InputError("--crest-factor must be >= 1");
  Multisine out;
  const int first = std::max(1, static_cast<int>(std::ceil(o.f_low_hz * o.duration_s - 1e-9)));
  const int last = static_cast<int>(std::floor(o.f_high_hz * o.duration_s + 1e-9));
  for (int k = first; k <= last; ++k) out.frequencies_hz.push_back(k / o.duration_s);
  if (out.frequencies_hz.empty()) {
    throw InputError("--band: no line k / duration (spacing " + std::to_string(1 / o.duration_s) +
                     " Hz) lies in it; widen it or lengthen the record");
  }
  const int n = static_cast<int>(std::llround(o.duration_s * o.rate_hz));
  const std::size_t lines = out.frequencies_hz.size();
  std::vector<double> phase(lines);
  for (std::size_t i = 0; i < lines; ++i) {  // Schroeder: phi_i = -pi i (i + 1) / F
    phase[i] = -kPi * static_cast<double>(i * (i + 1)) / static_cast<double>(lines);
  }
  std::vector<double> best = Synthesise(out.frequencies_hz, phase, n, o.rate_hz);
  double best_crest = CrestFactor(best);
  for (int it = 0; it < o.iterations && best_crest > o.crest_factor; ++it) {
    // Clip the present signal at the asked crest factor, keep the clipped signal's phases.
    std::vector<double> u = Synthesise(out.frequencies_hz, phase, n, o.rate_hz);
    double sum_sq = 0;
    for (double x : u) sum_sq += x * x;
    const double clip = o.crest_factor * std::sqrt(sum_sq / n);
    for (double& x : u) x = std::clamp(x, -clip, clip);
    for (std::size_t i = 0; i < lines; ++i) {
      const double w = 2 * kPi * out.frequencies_hz[i] / o.rate_hz;
      double re = 0, im = 0;
      for (int k = 0; k < n; ++k) {
        re += u[k] * std::cos(w * k);
        im -= u[k] * std::sin(w * k);
      }
      phase[i] = std::atan2(im, re);
    }
    std::vector<double> next = Synthesise(out.frequencies_hz, phase, n, o.rate_hz);
    const double crest = CrestFactor(next);
    if (crest < best_crest) {
      best_crest = crest;
      best = std::move(next);
    }
  }
  double peak = 0;
  for (double x : best) peak = std::max(peak, std::abs(x));
  for (double& x : best) x *= o.amplitude_v / peak;
  out.signal = {o.rate_hz, std::move(best)};
  out.crest_factor = best_crest;
  return out;
}

}  // namespace nhms
