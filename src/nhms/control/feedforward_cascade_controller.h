#pragma once
// casc-ff (docs/control.md "casc-ff: the pressure feed-forward"): CASC with LuGre friction
// compensation whose inner loop is told, besides p_Ld, the voltage that makes the chambers
// follow it: dp_Ld/dt from the outer loop's law (one more backstepping derivative) through the
// valve's inverse flow characteristic, added to the PID, which corrects the rest. As casc, the
// PID follows the pressure loop's estimated gain and spool lag, and the inverse the estimated
// beta and K_v (pressure_loop_gain_estimator.h). The flow it asks for is the one needed a lead
// ahead, the time the spool takes to pass a command on; its L2 rises on a load heavier than its
// model (heavy_load_schedule.h).

#include <string>

#include "nhms/control/adaptive_pressure_loop.h"
#include "nhms/control/backstepping_controller.h"
#include "nhms/control/controller.h"
#include "nhms/control/load_mass_estimator.h"
#include "nhms/control/valve_flow_inverse.h"

namespace nhms {

class FeedforwardCascadeController : public Controller {
 public:
  FeedforwardCascadeController(std::string name, const BacksteppingController& outer,
                               const AdaptivePressureLoop& inner, const ValveFlowInverse& valve,
                               double feedforward_lead_s, const LoadMassEstimator& mass);

  const PressureLoopGainEstimator& gain_estimator() const { return inner_.estimator(); }
  const LoadMassEstimator& mass_estimator() const { return mass_; }

  const std::string& name() const override { return name_; }
  void Reset() override;
  ControlOutput Update(const SensorSample& sensor, const Reference& reference) override;
  ControlOutput CountedUpdate(const SensorSample& sensor, const Reference& reference) override;
  const ControllerState& state() const override { return state_; }
  // As casc's: the pressure-loop estimates hold at their priors.
  void BypassInnerLoop() override { inner_.Bypass(); }

 private:
  template <typename S>
  ControlOutput UpdateOn(const SensorSample& measured, const Reference& reference);

  std::string name_;
  BacksteppingController outer_;
  AdaptivePressureLoop inner_;
  ValveFlowInverse valve_;
  LoadMassEstimator mass_;
  double lead_;           // s
  double last_rate_ = 0;  // Pa/s, dp_Ld/dt along the reference at the last update
  ControllerState state_;
};

}  // namespace nhms
