#pragma once
// Times compared and reported to the microsecond, the resolution of LCM's utime: a window, a run's
// span and a hold then agree however their doubles were summed.

#include <cmath>

namespace nhms {

// t (s) in whole microseconds, as a double.
inline double Microseconds(double t_s) { return std::round(t_s * 1e6); }

// t (s) rounded to the microsecond.
inline double RoundedToMicroseconds(double t_s) { return Microseconds(t_s) / 1e6; }

}  // namespace nhms
