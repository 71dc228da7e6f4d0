#include "nhms/excitation/prbs.h"

#include <cmath>
#include <cstdint>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

// Taps of a maximal-length Fibonacci LFSR, bit positions 1-based (Xilinx XAPP 052).
std::uint32_t Taps(int order) {
  static const std::uint32_t taps[21] = {0,
                                         0,
                                         0,
                                         (1u << 2) | (1u << 1),                          // 3: 3,2
                                         (1u << 3) | (1u << 2),                          // 4: 4,3
                                         (1u << 4) | (1u << 2),                          // 5: 5,3
                                         (1u << 5) | (1u << 4),                          // 6: 6,5
                                         (1u << 6) | (1u << 5),                          // 7: 7,6
                                         (1u << 7) | (1u << 5) | (1u << 4) | (1u << 3),  // 8
                                         (1u << 8) | (1u << 4),                          // 9: 9,5
                                         (1u << 9) | (1u << 6),                          // 10: 10,7
                                         (1u << 10) | (1u << 8),                         // 11: 11,9
                                         (1u << 11) | (1u << 5) | (1u << 3) | (1u << 0),  // 12
                                         (1u << 12) | (1u << 3) | (1u << 2) | (1u << 0),  // 13
                                         (1u << 13) | (1u << 4) | (1u << 2) | (1u << 0),  // 14
                                         (1u << 14) | (1u << 13),  // 15: 15,14
                                         (1u << 15) | (1u << 14) | (1u << 12) | (1u << 3),  // 16
                                         (1u << 16) | (1u << 13),  // 17: 17,14
                                         (1u << 17) | (1u << 10),  // 18: 18,11
                                         (1u << 18) | (1u << 5) | (1u << 1) | (1u << 0),  // 19
                                         (1u << 19) | (1u << 16)};  // 20: 20,17
  return taps[order];
}

}  // namespace

ExcitationSignal MakePrbs(const PrbsOptions& o) {
  if (!(o.duration_s > 0)) throw InputError("--duration must be > 0");
  if (!(o.rate_hz > 0)) throw InputError("--rate must be > 0");
  if (!(o.amplitude_v > 0)) throw InputError("--amplitude must be > 0");
  if (o.order < 3 || o.order > 20) throw InputError("--order must be within 3 .. 20");
  const double per_bit = o.clock_s * o.rate_hz;
  const long long samples_per_bit = std::llround(per_bit);
  if (samples_per_bit < 1 || std::abs(per_bit - static_cast<double>(samples_per_bit)) > 1e-9) {
    throw InputError("--clock must be a whole number of samples (1 / rate)");
  }
  const std::uint32_t mask = (1u << o.order) - 1;
  std::uint32_t state = o.seed & mask;
  if (state == 0) state = 1;
  const std::uint32_t taps = Taps(o.order);
  ExcitationSignal out{o.rate_hz, {}};
  const long long n = std::llround(o.duration_s * o.rate_hz);
  out.u.reserve(static_cast<std::size_t>(n));
  for (long long k = 0; k < n; ++k) {
    if (k > 0 && k % samples_per_bit == 0) {
      const std::uint32_t feedback = static_cast<std::uint32_t>(__builtin_parity(state & taps));
      state = ((state << 1) | feedback) & mask;
    }
    out.u.push_back((state & 1u) ? o.amplitude_v : -o.amplitude_v);
  }
  return out;
}

}  // namespace nhms
