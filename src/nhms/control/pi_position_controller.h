#pragma once
// "pi": the industrial baseline the seed cites (Bonchis et al. 2002), u = K_P e + K_I int e on
// the position error e = y_r - y of the same filtered reference, with conditional integration
// against windup and the output clamped to +-u_max.

#include <string>

#include "nhms/control/controller.h"

namespace nhms {

struct PiGains {
  double kp = 0;     // V/m
  double ki = 0;     // V/(m s)
  double u_max = 0;  // V
};

class PiPositionController : public Controller {
 public:
  PiPositionController(const PiGains& gains, double period_s);

  const std::string& name() const override;
  void Reset() override;
  ControlOutput Update(const SensorSample& sensor, const Reference& reference) override;
  ControlOutput CountedUpdate(const SensorSample& sensor, const Reference& reference) override;
  const ControllerState& state() const override { return state_; }

  double integral() const { return integral_; }  // V

 private:
  template <typename S>
  ControlOutput UpdateOn(const SensorSample& sensor, const Reference& reference);

  PiGains gains_;
  double period_;
  double integral_ = 0;  // V
  ControllerState state_;
};

}  // namespace nhms
