#pragma once
// Steps to levels drawn uniformly in +-amplitude (seeded), each held `hold_s`: the large-signal
// excitation that shows stiction, saturation and the valve's nonlinearity.

#include "nhms/excitation/excitation_signal.h"

namespace nhms {

struct StepsOptions {
  double duration_s = 0;
  double rate_hz = 200;
  double hold_s = 1;  // a whole number of samples
  double amplitude_v = 0;
  unsigned seed = 1;
};

// InputError naming the option for a hold that is not a whole number of samples, or a duration,
// rate or amplitude that is not positive.
ExcitationSignal MakeRandomSteps(const StepsOptions& options);

}  // namespace nhms
