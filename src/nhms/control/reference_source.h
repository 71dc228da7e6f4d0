#pragma once
// What the owner of a scenario computes each period (docs/control.md, trajectory initialisation):
// the raw reference r(t) of the scenario through the Bessel filter. The same in the controller node
// (nhms-ctrl, in process) and in nhms-sim --scenario, which publishes it for controllers outside
// the project, so both give the same reference bit for bit.

#include <memory>

#include "nhms/control/scenario.h"
#include "nhms/control/trajectory.h"

namespace nhms {

class ReferenceSource {
 public:
  ReferenceSource(std::unique_ptr<Scenario> scenario, double period_s, double bessel_cutoff_rad_s);

  // The reference at the current sample, from the filter state.
  Reference current() const { return trajectory_.output(); }
  // Advances the filter one period with r(t_k) held, the scenario read at t_k rounded to the
  // microsecond (LCM's utime): a step at t = 4 s falls on the same sample whether t came from the
  // plant or from a message.
  void Advance(double t_k);
  void Reset() { trajectory_.Reset(); }

  Scenario& scenario() { return *scenario_; }
  const Scenario& scenario() const { return *scenario_; }
  // The scenario when it is the setpoint one, else nullptr.
  SetpointScenario* setpoint_scenario() { return setpoints_; }

 private:
  std::unique_ptr<Scenario> scenario_;
  SetpointScenario* setpoints_;
  BesselTrajectory trajectory_;
};

}  // namespace nhms
