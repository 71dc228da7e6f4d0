#pragma once
// A multisine: equal-amplitude sines on the frequencies k / duration within a band, so the signal
// is periodic in the record and every line is excited by the same power. Schroeder's phases, then
// clipping iterations (Van der Ouderaa et al., 1977) lower the crest factor towards the one asked
// for; the signal is scaled to its peak.

#include <vector>

#include "nhms/excitation/excitation_signal.h"

namespace nhms {

struct MultisineOptions {
  double duration_s = 0;  // the period of the signal and the record
  double rate_hz = 200;
  double f_low_hz = 0;        // band, inclusive; lines k / duration_s within it
  double f_high_hz = 0;       // below rate / 2
  double amplitude_v = 0;     // peak
  double crest_factor = 1.6;  // asked for: iterations stop when reached (or after their number)
  int iterations = 200;
};

struct Multisine {
  ExcitationSignal signal;
  std::vector<double> frequencies_hz;
  double crest_factor = 0;  // reached
};

// InputError naming the option for a band without a line, one beyond Nyquist, or a duration,
// rate or amplitude that is not positive.
Multisine MakeMultisine(const MultisineOptions& options);

}  // namespace nhms
