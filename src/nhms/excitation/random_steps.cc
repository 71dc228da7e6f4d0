#include "nhms/excitation/random_steps.h"

#include <cmath>
#include <random>

#include "nhms/core/errors.h"

namespace nhms {

ExcitationSignal MakeRandomSteps(const StepsOptions& o) {
  if (!(o.duration_s > 0)) throw InputError("--duration must be > 0");
  if (!(o.rate_hz > 0)) throw InputError("--rate must be > 0");
  if (!(o.amplitude_v > 0)) throw InputError("--amplitude must be > 0");
  const double per_hold = o.hold_s * o.rate_hz;
  const long long samples_per_hold = std::llround(per_hold);
  if (samples_per_hold < 1 || std::abs(per_hold - static_cast<double>(samples_per_hold)) > 1e-9) {
    throw InputError("--hold must be a whole number of samples (1 / rate)");
  }
  // mt19937 is specified bit for bit by the standard; the uniform mapping is done here, since
  // std::uniform_real_distribution's is not.
  std::mt19937 generator(o.seed);
  ExcitationSignal out{o.rate_hz, {}};
  const long long n = std::llround(o.duration_s * o.rate_hz);
  double level = 0;
  for (long long k = 0; k < n; ++k) {
    if (k % samples_per_hold == 0) {
      const double unit = static_cast<double>(generator()) / 4294967295.0;  // 0 .. 1
      level = o.amplitude_v * (2 * unit - 1);
    }
    out.u.push_back(level);
  }
  return out;
}

}  // namespace nhms
