#include "nhms/experiment/run_limits.h"

#include <cmath>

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
  const double periods = duration_s / period_s;
  const std::string period =
      FormatNumber(period_s) + " s (control_period in " + period_source + ")";
  if (periods < 1 - 1e-9) {
    throw InputError(given + "shorter than one control period, " + period);
  }
  if (periods > static_cast<double>(kMaxPeriodsPerRun)) {
    throw InputError(given + "more than " + std::to_string(kMaxPeriodsPerRun) +
                     " control periods of " + period + ", at most " +
                     FormatNumber(static_cast<double>(kMaxPeriodsPerRun) * period_s) +
                     " s (each period's sample is kept in memory)");
  }
}

void RequireWholeTimesteps(const std::string& what, double period_s, double timestep_s,
                           const std::string& model) {
  const std::optional<long long> steps = WholeSteps(period_s, timestep_s);
  if (!steps || *steps < 1) {
    throw InputError(what + " " + FormatNumber(period_s) +
                     " s is not a whole number of the model's MuJoCo timesteps (" +
                     FormatNumber(timestep_s) + " s, " + model + ")");
  }
}

}  // namespace nhms
