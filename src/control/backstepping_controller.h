#pragma once
// The outer loop of CASC (CONTROL.md, seed section 3.2): adaptive backstepping on the load,
// two steps, with the load pressure as its input. Produces the desired load pressure p_Ld.

#include <array>

#include "control/controller.h"
#include "control/load_model.h"
#include "control/trajectory.h"
#include "core/signals.h"

namespace nhms {

// Defaults are the seed's (section 4); it gives no gamma_rho (config/controllers.yaml says how
// it was chosen).
struct BacksteppingGains {
  double l1 = 70, l2 = 70;                    // error-system gains, 1/s
  std::array<double, 2> gamma_theta{50, 50};  // Gamma = diag, adaptation of theta
  double gamma_rho = 0;                       // gamma, adaptation of rho = M/A, kg s^2/m^4
  double gamma_beta0 = 50, gamma_beta1 = 50;  // gamma_0, gamma_1
};

class BacksteppingController {
 public:
  // kLuGre: the full law (casc-lugre); kViscousOnly: the friction terms removed (casc).
  enum class Friction { kLuGre, kViscousOnly };

  // `model` is the controller's (starred) model; it sets the initial estimates.
  BacksteppingController(const LoadModel& model, const BacksteppingGains& gains, Friction friction,
                         double period_s);

  // The law at t_k from the estimates at t_k, then the update laws advance one period:
  // theta, rho and beta by explicit Euler, the bristle observers zf0, zf1 by the exact step of
  // their linear ODE with x2, r_g and z2 held (stable for every |v|, as LuGre solvers do).
  // Returns p_Ld, Pa. Fills the backstepping fields of `state`.
  double Update(const SensorSample& sensor, const Reference& reference, ControllerState* state);
  void Reset();

  Friction friction() const { return friction_; }

 private:
  LoadModel model_;
  BacksteppingGains gains_;
  Friction friction_;
  double period_;

  std::array<double, 2> theta_hat_{};
  double rho_hat_ = 0, beta0_hat_ = 0, beta1_hat_ = 0, zf0_hat_ = 0, zf1_hat_ = 0;
};

}  // namespace nhms
