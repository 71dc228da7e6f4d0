#pragma once
// A closed-loop identification experiment's controller (docs/identification.md): a stabilising
// controller (e.g. the PI) with an excitation added to its valve voltage, the sum clamped to
// +-u_max. The plant stays off its end stops while the excitation moves it; the voltage the
// valve gets is the command (and the controller state's u), so a log of the run has it.

#include <memory>
#include <string>

#include "nhms/control/controller.h"
#include "nhms/control/controller_config.h"
#include "nhms/experiment/voltage_schedule.h"
#include "nhms/nodes/control_node.h"

namespace nhms {

class ExcitedController : public Controller {
 public:
  // `excitation`: one voltage column (u), read by the sample's time.
  ExcitedController(std::unique_ptr<Controller> inner, VoltageSchedule excitation, double u_max_v);

  const std::string& name() const override { return inner_->name(); }
  void Reset() override;
  ControlOutput Update(const SensorSample& sensor, const Reference& reference) override;
  ControlOutput CountedUpdate(const SensorSample& sensor, const Reference& reference) override;
  const ControllerState& state() const override { return state_; }

 private:
  ControlOutput Excite(const SensorSample& sensor, ControlOutput out);
  std::unique_ptr<Controller> inner_;
  VoltageSchedule excitation_;
  double u_max_;
  ControllerState state_;
};

// The node of MakeControlNode with its controller excited by the schedule at `excitation_path`
// (header t,u; past its last row the last voltage holds, as in open loop). InputError for an
// unknown controller or scenario or a malformed schedule.
std::unique_ptr<ControlNode> MakeExcitedControlNode(const std::string& controller,
                                                    const std::string& scenario,
                                                    const ControllerConfig& config,
                                                    const std::string& excitation_path);

}  // namespace nhms
