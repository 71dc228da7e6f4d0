#pragma once
// A pseudo-random binary sequence: a maximum-length shift register of `order` bits (period
// 2^order - 1 clock intervals), +-amplitude, held `clock_s` per bit. Its power is flat up to about
// 0.44 / clock_s.

#include "nhms/excitation/excitation_signal.h"

namespace nhms {

struct PrbsOptions {
  double duration_s = 0;
  double rate_hz = 200;
  double clock_s = 0.02;  // a whole number of samples
  int order = 10;         // 3 .. 20
  double amplitude_v = 0;
  unsigned seed = 1;  // the register's start state (not 0)
};

// InputError naming the option for an order outside 3..20, a clock that is not a whole number of
// samples, or a duration, rate or amplitude that is not positive.
ExcitationSignal MakePrbs(const PrbsOptions& options);

}  // namespace nhms
