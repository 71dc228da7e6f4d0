#include "nhms/core/whole_steps.h"

#include <cmath>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"

namespace nhms {

std::optional<long long> WholeSteps(double duration_s, double step_s) {
  if (!std::isfinite(duration_s) || !std::isfinite(step_s) || duration_s < 0 || step_s <= 0) {
    return std::nullopt;
  }
  const double n = std::round(duration_s / step_s);
  if (std::abs(n * step_s - duration_s) > 1e-6 * step_s) return std::nullopt;
  return static_cast<long long>(n);
}

long long RequireWholeTimesteps(const std::string& what, double duration_s, double timestep_s,
                                const std::string& model) {
  const std::optional<long long> steps = WholeSteps(duration_s, timestep_s);
  if (!steps || *steps < 1) {
    throw InputError(what + " " + FormatNumber(duration_s) +
                     " s is not a whole number of the model's MuJoCo timesteps (" +
                     FormatNumber(timestep_s) + " s, " + model + ")");
  }
  return *steps;
}

std::int64_t RequirePeriodsIn(const std::string& what, double duration_s, double period_s,
                              const std::string& period_source) {
  const double periods = duration_s / period_s;
  if (!(periods >= 1 - 1e-9)) {  // the rounding of decimal numbers, as WholeSteps
    throw InputError(what + " " + FormatNumber(duration_s) +
                     " s is shorter than one control period (" + FormatNumber(period_s) + " s, " +
                     period_source + ")");
  }
  // 2^53: the largest count a double holds exactly (and far below the range of llround).
  if (periods > 9007199254740992.0) {
    throw InputError(what + " " + FormatNumber(duration_s) +
                     " s is more than 2^53 control periods (" + FormatNumber(period_s) + " s, " +
                     period_source + ")");
  }
  return std::llround(periods);
}

}  // namespace nhms
