#pragma once
// The controller side of the loop as one unit, the same in process and behind LCM: scenario,
// trajectory initialisation and control law, advanced once per control period.

#include <memory>
#include <string>

#include "nhms/control/controller.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/op_count.h"
#include "nhms/control/reference_source.h"
#include "nhms/control/scenario.h"

namespace nhms {

class ControlNode {
 public:
  ControlNode(std::unique_ptr<Scenario> scenario, std::unique_ptr<Controller> controller,
              double period_s, double bessel_cutoff_rad_s);

  // One period: reference at t_k from the filter state, control law, then the filter advances
  // with r(t_k) held. Call exactly once per sample k. A sample that is not finite is refused
  // with InputError (it can only come from a message that should not have been sent). A command
  // or controller state that is not finite is a fault (docs/control.md): RuntimeFault naming the
  // time, the controller and its last finite state, which state() still holds.
  ControlOutput Step(const SensorSample& sensor);
  void Reset();

  // With counting on, Step runs the controller's update on CountingScalar (bit-identical) and
  // keeps the operations it made; Reset clears them.
  void set_count_ops(bool on) { count_ops_ = on; }
  OpsPerUpdate ops_per_update() const;

  // After the last update, with the setpoints the scenario has refused so far.
  const ControllerState& state() const { return state_; }
  // The reference the last update tracked, every derivative the trajectory gives.
  const Reference& reference() const { return tracked_; }
  Scenario& scenario() { return reference_.scenario(); }
  // The scenario when it is the setpoint one, else nullptr.
  SetpointScenario* setpoint_scenario() { return reference_.setpoint_scenario(); }
  const Controller& controller() const { return *controller_; }
  Controller& controller() { return *controller_; }
  double period() const { return period_; }

 private:
  ReferenceSource reference_;
  std::unique_ptr<Controller> controller_;
  double period_;
  ControllerState state_;
  Reference tracked_;
  bool count_ops_ = false;
  OpCount ops_;       // summed over the counted updates since Reset
  long counted_ = 0;  // updates counted
};

// The node of `nhms-ctrl --controller NAME --scenario NAME`, built from a config; InputError
// naming an unknown controller or scenario, or a malformed scenario file.
std::unique_ptr<ControlNode> MakeControlNode(const std::string& controller,
                                             const std::string& scenario,
                                             const ControllerConfig& config);

// The limits the config sets on its scenarios (control period, setpoint range).
ScenarioLimits ScenarioLimitsOf(const ControllerConfig& config);

}  // namespace nhms
