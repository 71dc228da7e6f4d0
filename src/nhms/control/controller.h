#pragma once
// A position controller: one update per control period, from the measurement and the filtered
// reference at t_k to the command held over [t_k, t_k+1).

#include <array>
#include <string>

#include "nhms/control/trajectory.h"
#include "nhms/core/signals.h"

namespace nhms {

// What a controller exposes for telemetry (the NHMS_CONTROLLER_STATE message). Fields a
// controller does not have stay 0.
struct ControllerState {
  double t = 0;
  Reference reference;           // y_r, dy_r/dt, d2y_r/dt2
  double z1 = 0, z2 = 0;         // backstepping errors; pi: z1 = y - y_r
  std::array<double, 2> theta_hat{};  // 1/s^2, 1/s
  double rho_hat = 0;            // M*/A*, kg/m^2
  double beta0_hat = 0, beta1_hat = 0;  // sigma_0*/M* (1/s^2), sigma_1*/M* (1/s)
  double zf0_hat = 0, zf1_hat = 0;      // filtered bristle estimates, m
  double p_l_desired = 0;        // Pa
  double u = 0;                  // V
  // Setpoints the scenario refused so far (beyond the stroke less its margin, or not finite):
  // filled in by the ControlNode, not the control law.
  long setpoints_refused = 0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual const std::string& name() const = 0;  // "casc-lugre", "casc", "pi", "bs2"
  virtual void Reset() = 0;
  virtual ControlOutput Update(const SensorSample& sensor, const Reference& reference) = 0;
  // The same update, bit for bit, run on CountingScalar: it adds its operations to
  // op_count_tally (control/op_count.h).
  virtual ControlOutput CountedUpdate(const SensorSample& sensor, const Reference& reference) = 0;
  virtual const ControllerState& state() const = 0;
};

}  // namespace nhms
