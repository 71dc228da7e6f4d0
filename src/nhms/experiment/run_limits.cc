#include "nhms/experiment/run_limits.h"

#include <cmath>

#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/whole_steps.h"

namespace nhms {

void RequireRunDuration(const std::string& flag, double duration_s, double period_s,
                        const std::string& period_source) {
  const std::string given = flag + " " + FormatNumber(duration_s) + ": ";
  if (!std::isfinite(duration_s) || duration_s <= 0) {
    throw InputError(given + "must be a finite number of seconds > 0");
  }
  const std::string period =
      FormatNumber(period_s) + " s (control_period in " + period_source + ")";
  if (duration_s / period_s > static_cast<double>(kMaxPeriodsPerRun)) {
    throw InputError(given + "more than " + std::to_string(kMaxPeriodsPerRun) +
                     " control periods of " + period + ", at most " +
                     FormatNumber(static_cast<double>(kMaxPeriodsPerRun) * period_s) +
                     " s (each period's sample is kept in memory)");
  }
  RequirePeriodsIn(flag, duration_s, period_s, "control_period in " + period_source);
}

void RequireRunSteps(const std::string& flag, double duration_s, const Plant& plant) {
  const double steps = duration_s / plant.timestep();
  if (steps <= kMaxMujocoStepsPerRun) return;
  throw InputError(flag + " " + FormatNumber(duration_s) + " s: " + FormatNumber(steps, 3) +
                   " MuJoCo steps of " + FormatNumber(plant.timestep()) + " s (" + plant.source() +
                   "), more than " + FormatNumber(kMaxMujocoStepsPerRun, 3) +
                   ", the limit of one run");
}

RunPeriod RunPeriodOf(const ControllerConfig& config, const std::string& controller) {
  if (controller.empty()) return {config.period, "control_period"};
  return {config.PeriodOf(controller), config.PeriodKeyOf(controller)};
}

void CheckRunsAgainstModel(const ControllerConfig& config, const std::vector<RunPeriod>& periods,
                           const std::string& scenario, const Plant& plant) {
  CheckValveRange(config, plant.parameters().u_max, plant.source());
  for (const RunPeriod& run : periods) {
    RequireWholeTimesteps(config.source + ": " + run.key, run.period_s, plant.timestep(),
                          plant.source());
  }
  // Only setpoints and a CSV's r are bounded by the config's stroke: the paper runs on any model.
  if (scenario == kSetpointScenario || IsScenarioFile(scenario))
    CheckSetpointStroke(config, plant.parameters().stroke, plant.source());
}

}  // namespace nhms
