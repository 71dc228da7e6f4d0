#include "control/controller_factory.h"

#include "control/cascade_controller.h"
#include "control/pi_position_controller.h"
#include "core/errors.h"

namespace nhms {

const std::vector<std::string>& ControllerNames() {
  static const std::vector<std::string> kNames = {"casc-lugre", "casc", "pi"};
  return kNames;
}

std::unique_ptr<Controller> MakeController(const std::string& name,
                                           const ControllerConfig& config) {
  if (name == "casc-lugre" || name == "casc") {
    const auto friction = name == "casc-lugre" ? BacksteppingController::Friction::kLuGre
                                               : BacksteppingController::Friction::kViscousOnly;
    return std::make_unique<CascadeController>(
        name,
        BacksteppingController(config.DesignModel(), config.backstepping, friction, config.period),
        PressurePid(config.pressure_pid, config.period));
  }
  if (name == "pi") return std::make_unique<PiPositionController>(config.pi, config.period);
  std::string valid;
  for (const std::string& n : ControllerNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("unknown controller '" + name + "' (valid: " + valid + ")");
}

}  // namespace nhms
