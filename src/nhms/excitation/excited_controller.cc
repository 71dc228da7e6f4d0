#include "nhms/excitation/excited_controller.h"

#include <algorithm>
#include <utility>

#include "nhms/control/controller_registry.h"
#include "nhms/control/scenario.h"

namespace nhms {

ExcitedController::ExcitedController(std::unique_ptr<Controller> inner, VoltageSchedule excitation,
                                     double u_max_v)
    : inner_(std::move(inner)), excitation_(std::move(excitation)), u_max_(u_max_v) {}

void ExcitedController::Reset() {
  inner_->Reset();
  state_ = inner_->state();
}

ControlOutput ExcitedController::Excite(const SensorSample& sensor, ControlOutput out) {
  out.u = std::clamp(out.u + excitation_.VoltageAt(sensor.t)[0], -u_max_, u_max_);
  state_ = inner_->state();
  state_.u = out.u;
  return out;
}

ControlOutput ExcitedController::Update(const SensorSample& sensor, const Reference& reference) {
  return Excite(sensor, inner_->Update(sensor, reference));
}

ControlOutput ExcitedController::CountedUpdate(const SensorSample& sensor,
                                               const Reference& reference) {
  return Excite(sensor, inner_->CountedUpdate(sensor, reference));
}

std::unique_ptr<ControlNode> MakeExcitedControlNode(const std::string& controller,
                                                    const std::string& scenario,
                                                    const ControllerConfig& config,
                                                    const std::string& excitation_path) {
  auto excited = std::make_unique<ExcitedController>(
      MakeController(controller, config),
      VoltageSchedule::FromFile(excitation_path, {kSingleVoltageColumn}), config.hydraulics.u_max);
  return std::make_unique<ControlNode>(MakeScenario(scenario, ScenarioLimitsOf(config)),
                                       std::move(excited), config.PeriodOf(controller),
                                       config.bessel_cutoff);
}

}  // namespace nhms
