#pragma once
// CASC (seed Fig. 2): the adaptive backstepping outer loop asks for a load pressure, the PID
// inner loop turns it into a valve voltage. "casc-lugre" with LuGre friction compensation,
// "casc" without.

#include <string>

#include "nhms/control/backstepping_controller.h"
#include "nhms/control/controller.h"
#include "nhms/control/pressure_loop_gain_estimator.h"
#include "nhms/control/pressure_pid.h"

namespace nhms {

class CascadeController : public Controller {
 public:
  // `adaptation_stroke`: |y| (m) beyond which the gain estimate holds, as the outer loop's.
  CascadeController(std::string name, const BacksteppingController& outer,
                    const PressurePid& inner, const PressureLoopGainEstimator& gain,
                    const PidNormalisation& normalisation, double adaptation_stroke);

  const std::string& name() const override { return name_; }
  void Reset() override;
  ControlOutput Update(const SensorSample& sensor, const Reference& reference) override;
  ControlOutput CountedUpdate(const SensorSample& sensor, const Reference& reference) override;
  const ControllerState& state() const override { return state_; }
  // The pressure-loop estimates hold at their priors: with the valve bypassed the chambers'
  // pressures do not move, and what the estimator made of that would reach the outer loop
  // through L1's schedule.
  void BypassInnerLoop() override { inner_loop_bypassed_ = true; }
  const PressureLoopGainEstimator& gain_estimator() const { return gain_; }

 private:
  template <typename S>
  ControlOutput UpdateOn(const SensorSample& sensor, const Reference& reference);

  std::string name_;
  BacksteppingController outer_;
  PressurePid inner_;
  PressureLoopGainEstimator gain_;
  PidNormalisation normalisation_;
  double adaptation_stroke_;
  ControllerState state_;
  bool inner_loop_bypassed_ = false;
};

}  // namespace nhms
