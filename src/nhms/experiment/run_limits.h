#pragma once
// What one closed-loop run may ask for, checked up front (exit 2) instead of being found out as
// an allocation failure, an all-zero summary or a frozen plant.

#include <cstdint>
#include <string>
#include <vector>

#include "nhms/control/controller_config.h"
#include "nhms/plant/plant.h"

namespace nhms {

// A run keeps one trace sample (184 B) per control period in memory, and nhms-run keeps every
// controller's: 10^6 periods is 184 MB a run, 5000 s of simulated time at 200 Hz.
inline constexpr std::int64_t kMaxPeriodsPerRun = 1000000;

// InputError naming `flag` unless duration_s is finite, > 0, at least one control period
// (period_s, from `period_source`) and at most kMaxPeriodsPerRun periods.
void RequireRunDuration(const std::string& flag, double duration_s, double period_s,
                        const std::string& period_source);

// The MuJoCo steps one run may take: about an hour of this machine's stepping (a step of the
// project's model takes a few microseconds), 250 000 s of simulated time at its 0.25 ms.
inline constexpr double kMaxMujocoStepsPerRun = 1e9;

// InputError "FLAG X s: N MuJoCo steps of H s (MODEL), more than 1e+09" when a run of
// duration_s on `plant` would take more steps than kMaxMujocoStepsPerRun.
void RequireRunSteps(const std::string& flag, double duration_s, const Plant& plant);

// One run's control period and the config key it is read from, e.g. {0.005, "control_period"}.
struct RunPeriod {
  double period_s = 0;
  std::string key;
};

// The period `controller` runs at and its key (bs2's own section's, else control_period); an
// empty name, a controller from outside the project, runs at control_period.
RunPeriod RunPeriodOf(const ControllerConfig& config, const std::string& controller);

// What the runs need of the model, checked before any starts, by whoever has the model loaded
// (nhms-run in process, nhms-sim --check over LCM): the config's u_max is the model's, each
// period a whole number of the model's timesteps, and for the setpoint scenario the config's
// stroke within the model's. InputError naming the config file and key, and the model file.
void CheckRunsAgainstModel(const ControllerConfig& config, const std::vector<RunPeriod>& periods,
                           const std::string& scenario, const Plant& plant);

}  // namespace nhms
