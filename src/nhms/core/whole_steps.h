#pragma once
// "A whole number of timesteps" and "how many periods a run has": the one test of each that every
// period and duration passes before MuJoCo steps it (the plant, the sim node, the open loop,
// nhms-run's and nhms-sim's checks), with one message each.

#include <cstdint>
#include <optional>
#include <string>

namespace nhms {

// How many steps of step_s make duration_s, when that is a whole number to within 1e-6 of a step
// (the rounding of a period written in decimal); nullopt when it is not, or either is not finite
// or duration_s < 0.
std::optional<long long> WholeSteps(double duration_s, double step_s);

// The steps of WholeSteps, at least one. Else InputError "WHAT X s is not a whole number of the
// model's MuJoCo timesteps (H s, MODEL)": `what` names the period (a flag, a config key),
// `model` the file the timestep is from.
long long RequireWholeTimesteps(const std::string& what, double duration_s, double timestep_s,
                                const std::string& model);

// The control periods in a run of duration_s (the nearest whole number: a duration written in
// decimal). Else InputError "WHAT X s is shorter than one control period (T s, SOURCE)" (or more
// than 2^53 of them): `what` names the duration (e.g. "--duration"), `period_source` where the
// period is from.
std::int64_t RequirePeriodsIn(const std::string& what, double duration_s, double period_s,
                              const std::string& period_source);

}  // namespace nhms
