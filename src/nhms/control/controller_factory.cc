#include "nhms/control/controller_factory.h"

#include <algorithm>

#include "nhms/control/cascade_controller.h"
#include "nhms/control/feedforward_cascade_controller.h"
#include "nhms/control/full_backstepping_controller.h"
#include "nhms/control/pi_position_controller.h"
#include "nhms/core/errors.h"

namespace nhms {

const std::vector<std::string>& ControllerNames() {
  static const std::vector<std::string> kNames = {"casc-lugre", "casc", "pi", "bs2", "casc-ff"};
  return kNames;
}

std::string JoinedControllerNames(const std::string& separator) {
  std::string joined;
  for (const std::string& n : ControllerNames()) joined += (joined.empty() ? "" : separator) + n;
  return joined;
}

void RequireControllerName(const std::string& name) {
  const std::vector<std::string>& names = ControllerNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  throw InputError("unknown controller '" + name + "' (valid: " + JoinedControllerNames(", ") +
                   ")");
}

std::unique_ptr<Controller> MakeController(const std::string& name,
                                           const ControllerConfig& config) {
  RequireControllerName(name);
  if (name == "casc-lugre" || name == "casc") {
    const auto friction = name == "casc-lugre" ? BacksteppingController::Friction::kLuGre
                                               : BacksteppingController::Friction::kViscousOnly;
    return std::make_unique<CascadeController>(
        name,
        BacksteppingController(config.DesignModel(), config.backstepping, config.estimate_bounds,
                               friction, config.period),
        PressurePid(config.pressure_pid, config.period));
  }
  if (name == "casc-ff") {
    const FeedforwardCascadeSettings& ff = config.casc_ff;
    return std::make_unique<FeedforwardCascadeController>(
        name,
        BacksteppingController(config.DesignModel(), ff.backstepping, config.estimate_bounds,
                               BacksteppingController::Friction::kLuGre, config.period),
        PressurePid(ff.pid, config.period), ValveFlowInverse(ff.hydraulics));
  }
  if (name == "bs2") return std::make_unique<FullBacksteppingController>(config.bs2);
  return std::make_unique<PiPositionController>(config.pi, config.period);
}

}  // namespace nhms
