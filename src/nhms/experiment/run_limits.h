#pragma once
// What one closed-loop run may ask for, checked up front (exit 2) instead of being found out as
// an allocation failure, an all-zero summary or a frozen plant.

#include <cstdint>
#include <string>

namespace nhms {

// A run keeps one trace sample (184 B) per control period in memory, and nhms-run keeps every
// controller's: 10^6 periods is 184 MB a run, 5000 s of simulated time at 200 Hz.
inline constexpr std::int64_t kMaxPeriodsPerRun = 1000000;

// InputError naming `flag` unless duration_s is finite, > 0, at least one control period
// (period_s, from `period_source`) and at most kMaxPeriodsPerRun periods.
void RequireRunDuration(const std::string& flag, double duration_s, double period_s,
                        const std::string& period_source);

// InputError unless period_s (named by `what`, e.g. "config.yaml: control_period") is a whole
// number, at least 1, of the model's MuJoCo timestep (timestep_s, of `model`).
void RequireWholeTimesteps(const std::string& what, double period_s, double timestep_s,
                           const std::string& model);

}  // namespace nhms
