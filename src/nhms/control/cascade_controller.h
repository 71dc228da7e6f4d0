#pragma once
// CASC (seed Fig. 2): the adaptive backstepping outer loop asks for a load pressure, the PID
// inner loop turns it into a valve voltage. "casc-lugre" with LuGre friction compensation,
// "casc" without.

#include <string>

#include "nhms/control/adaptive_pressure_loop.h"
#include "nhms/control/backstepping_controller.h"
#include "nhms/control/controller.h"

namespace nhms {

class CascadeController : public Controller {
 public:
  CascadeController(std::string name, const BacksteppingController& outer,
                    const AdaptivePressureLoop& inner);

  const std::string& name() const override { return name_; }
  void Reset() override;
  ControlOutput Update(const SensorSample& sensor, const Reference& reference) override;
  ControlOutput CountedUpdate(const SensorSample& sensor, const Reference& reference) override;
  const ControllerState& state() const override { return state_; }
  // The pressure-loop estimates hold at their priors: with the valve bypassed the chambers'
  // pressures do not move, and what the estimator made of that would reach the outer loop
  // through L1's schedule.
  void BypassInnerLoop() override { inner_.Bypass(); }
  const PressureLoopGainEstimator& gain_estimator() const { return inner_.estimator(); }

 private:
  template <typename S>
  ControlOutput UpdateOn(const SensorSample& measured, const Reference& reference);

  std::string name_;
  BacksteppingController outer_;
  AdaptivePressureLoop inner_;
  ControllerState state_;
};

}  // namespace nhms
