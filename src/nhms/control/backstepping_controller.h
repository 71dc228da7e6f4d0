#pragma once
// The outer loop of CASC (docs/control.md, seed section 3.2): adaptive backstepping on the load,
// two steps, with the load pressure as its input. Produces the desired load pressure p_Ld.

#include <array>
#include <optional>

#include "nhms/control/backstepping_law.h"
#include "nhms/control/controller.h"
#include "nhms/control/estimate_bounds.h"
#include "nhms/control/heavy_load_schedule.h"
#include "nhms/control/load_model.h"
#include "nhms/control/position_gain_schedule.h"
#include "nhms/control/rest_hold.h"
#include "nhms/control/trajectory.h"
#include "nhms/core/signals.h"

namespace nhms {

// The gains in the SI form of the update laws. Defaults are the seed's (section 4); it gives no
// gamma_rho. config/controllers.yaml gives the adaptation gains normalised (per second, on
// regressors and errors divided by their scales) and says how they were chosen;
// ReadControllerConfig turns them into these.
struct BacksteppingGains {
  double l1 = 70, l2 = 70;                          // error-system gains, 1/s
  std::array<double, 2> gamma_theta{50, 50};        // Gamma = diag, 1/(m^2 s) and 1/m^2
  double gamma_rho = 0;                             // gamma, adaptation of rho = M/A, kg s^2/m^4
  double gamma_beta0 = 50, gamma_beta1 = 50;        // gamma_0 1/(m^2 s), gamma_1 1/m^2
  double gamma_bias = 0;                            // gamma_b, adaptation of F_bias/M, 1/s
  std::optional<PositionGainSchedule> l1_schedule;  // none: L1 = l1 throughout
  std::optional<HeavyLoadSchedule> heavy_load;      // none: L2 = l2 throughout
  RestHoldSettings rest_hold;                       // zone 0: never holds
};

// The initial estimates from the controller's model (docs/control.md): the priors that the
// adaptation starts from and that the config's boxes and normalised gains are relative to.
struct BacksteppingEstimates {
  std::array<double, 2> theta{};  // [-k/M, -(d + sigma_1 + sigma_2)/M], 1/s^2, 1/s
  double rho = 0;                 // M/A, kg/m^2
  double beta0 = 0, beta1 = 0;    // sigma_0/M (1/s^2), sigma_1/M (1/s)

  static BacksteppingEstimates Prior(const LoadModel& model);
};

class BacksteppingController {
 public:
  // kLuGre: the full law (casc-lugre); kViscousOnly: the friction terms removed (casc).
  enum class Friction { kLuGre, kViscousOnly };

  // `model` is the controller's (starred) model; it sets the initial estimates.
  BacksteppingController(const LoadModel& model, const BacksteppingGains& gains,
                         const EstimateBounds& bounds, Friction friction, double period_s);

  // The law at t_k from the estimates at t_k, then the update laws advance one period:
  // theta, rho, beta and the bias by explicit Euler, the bristle observers zf0, zf1 by the
  // exact step of their linear ODE with x2, r_g and z2 held (stable for every |v|, as LuGre
  // solvers do).
  // Each advanced estimate is projected onto its box. With `adapt` false (the valve saturated,
  // the load near an end stop) the estimates hold and only the observers advance: what the
  // error does then says nothing about the parameters. Returns p_Ld, Pa. Fills the
  // backstepping fields of `state`.
  // On the scalar S: double, or CountingScalar for the cost count (the same arithmetic).
  template <typename S = double>
  S Update(const SensorSample& sensor, const Reference& reference, bool adapt,
           ControllerState* state);

  // The same update, and also dp_Ld/dt at t_k for casc-ff (docs/control.md "casc-ff"): the
  // law's derivative along the reference (x1 = y_r, x2 = dy_r, dx2/dt = ddy_r, d3y_r/dt3 from the
  // filter), with the estimates moving as this update moves them over the coming period.
  // Returns {p_Ld (Pa), dp_Ld/dt (Pa/s)}.
  template <typename S = double>
  std::array<S, 2> UpdateWithRate(const SensorSample& sensor, const Reference& reference,
                                  bool adapt, ControllerState* state);
  void Reset();
  // L1 for the next updates from the pressure loop's estimated beta ratio theta_b, by the
  // gains' schedule (none: l1), and L2 from the estimated mass ratio M_hat / M* (none: l2),
  // gated by the same theta_b. They move as slowly as the estimates do, so the law keeps
  // dalpha1/dt = -L1 (x2 - dy_r) and leaves out dL1/dt z1 and dL2/dt z2.
  void ScheduleOn(double bulk_ratio, double mass_ratio = 1);

  // The estimates the next Update starts from (its law uses them; ControllerState reports all
  // but the bias).
  const OuterLoopEstimates& estimates() const { return estimates_; }
  // Whether the last update held at rest (rest_hold.h), and the pressure PID's K_I factor.
  const RestHold& rest_hold() const { return hold_; }
  double period() const { return period_; }  // s
  // The sensor sample the cascade feeds back: as measured, but settled at a still target (at the
  // last update) with rest_hold's difference_velocity share of v from (y_k - y_k-1) / T, where a
  // position quantum of 1 um is 0.2 mm/s and the velocity sensor's noise is more (rest_hold.h).
  SensorSample AtRest(const SensorSample& sensor) const;

 private:
  LoadModel model_;
  BacksteppingGains gains_;
  EstimateBounds bounds_;
  Friction friction_;
  double period_;
  double l1_;  // 1/s, the position gain in use: gains_.l1, or scheduled
  double l2_;  // 1/s, the velocity gain in use: gains_.l2, or scheduled

  // The law at t_k, then the update laws. With rate given, *rate gets dp_Ld/dt.
  template <typename S>
  S Advance(const SensorSample& sensor, const Reference& reference, bool adapt,
            ControllerState* state, S* rate);

  OuterLoopEstimates estimates_;
  RestHold hold_;
  double last_y_ = 0;  // m, y at the last update
  bool first_ = true;
};

}  // namespace nhms
