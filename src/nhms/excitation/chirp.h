#pragma once
// A sine swept from f_low to f_high over the record, linearly or logarithmically in frequency.

#include "nhms/excitation/excitation_signal.h"

namespace nhms {

struct ChirpOptions {
  double duration_s = 0;
  double rate_hz = 200;
  double f_low_hz = 0;   // > 0 for a logarithmic sweep
  double f_high_hz = 0;  // below rate / 2
  double amplitude_v = 0;
  bool logarithmic = false;
};

// InputError naming the option for a band beyond Nyquist or empty, a logarithmic sweep from 0 Hz,
// or a duration, rate or amplitude that is not positive.
ExcitationSignal MakeChirp(const ChirpOptions& options);

}  // namespace nhms
