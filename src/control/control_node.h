#pragma once
// The controller side of the loop as one unit, the same in process and behind LCM: scenario,
// trajectory initialisation and control law, advanced once per control period.

#include <memory>

#include "control/controller.h"
#include "control/scenario.h"
#include "control/trajectory.h"

namespace nhms {

class ControlNode {
 public:
  ControlNode(std::unique_ptr<Scenario> scenario, std::unique_ptr<Controller> controller,
              double period_s, double bessel_cutoff_rad_s);

  // One period: reference at t_k from the filter state, control law, then the filter advances
  // with r(t_k) held. Call exactly once per sample k.
  ControlOutput Step(const SensorSample& sensor);
  void Reset();

  const ControllerState& state() const { return controller_->state(); }
  Scenario& scenario() { return *scenario_; }
  const Controller& controller() const { return *controller_; }
  double period() const { return period_; }

 private:
  std::unique_ptr<Scenario> scenario_;
  std::unique_ptr<Controller> controller_;
  BesselTrajectory trajectory_;
  double period_;
};

}  // namespace nhms
