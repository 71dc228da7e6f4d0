#include "nhms/excitation/chirp.h"

#include <cmath>

#include "nhms/core/errors.h"

namespace nhms {

ExcitationSignal MakeChirp(const ChirpOptions& o) {
  constexpr double kPi = 3.14159265358979323846;
  if (!(o.duration_s > 0)) throw InputError("--duration must be > 0");
  if (!(o.rate_hz > 0)) throw InputError("--rate must be > 0");
  if (!(o.amplitude_v > 0)) throw InputError("--amplitude must be > 0");
  if (!(o.f_low_hz >= 0 && o.f_low_hz < o.f_high_hz && o.f_high_hz < o.rate_hz / 2)) {
    throw InputError("--band F1-F2 must have 0 <= F1 < F2 < rate / 2");
  }
  if (o.logarithmic && !(o.f_low_hz > 0)) throw InputError("--log: the band must start above 0 Hz");
  ExcitationSignal out{o.rate_hz, {}};
  const long long n = std::llround(o.duration_s * o.rate_hz);
  const double T = o.duration_s;
  for (long long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / o.rate_hz;
    double phase = 0;  // 2 pi times the integral of f over [0, t]
    if (o.logarithmic) {
      const double ratio = o.f_high_hz / o.f_low_hz;
      phase = 2 * kPi * o.f_low_hz * T / std::log(ratio) * (std::pow(ratio, t / T) - 1);
    } else {
      phase = 2 * kPi * (o.f_low_hz * t + (o.f_high_hz - o.f_low_hz) * t * t / (2 * T));
    }
    out.u.push_back(o.amplitude_v * std::sin(phase));
  }
  return out;
}

}  // namespace nhms
