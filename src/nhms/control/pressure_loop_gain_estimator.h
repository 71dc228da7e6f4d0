#pragma once
// An online estimate of the pressure loop's gain for casc's inner loop (docs/control.md
// "Inner loop: the gain it knows"). The chamber equation, symmetric chambers at mid stroke,
//
//     dp_L/dt = (2 beta / V0) (K_v x_v sqrt((p_S - s p_L) / 2) - A v - C_l p_L),
//
// is linear in theta = [beta K_v / (beta K_v)*, beta / beta*] (starred: nominal_hydraulics):
// dp_L/dt = theta_q phi_q - theta_b phi_b, phi_q the nominal valve flow (its overlap removed) of
// the nominal spool's response to the controller's own past voltages, phi_b the load and leakage
// flow, both times 2 beta* / V0. Over one period p_L,k+1 - p_L,k = theta' Phi_k, the load flow's
// integral exact from the measured A (y_k+1 - y_k). Both sides
// go through the same first-order filter (1 - c) / (1 - c z^-1), c = exp(-lambda T), so p_L is
// never differenced on its own; RLS with exponential forgetting fits theta, the covariance capped
// against wind-up, each step projected onto the box in the metric of P^-1. It holds still while
// the valve was saturated, near an end stop, or while the filtered opening is too small to tell a
// gain (the valve's overlap passes no flow there).

#include <array>

#include "nhms/control/estimate_bounds.h"
#include "nhms/control/op_count.h"
#include "nhms/control/valve_flow_inverse.h"

namespace nhms {

struct PressureGainEstimatorSettings {
  double filter_rate = 0;         // lambda, 1/s, of the filter on both sides
  double forgetting_time = 0;     // s: the forgetting factor is exp(-T / forgetting_time)
  double initial_covariance = 0;  // P_0 = this x I, on theta (dimensionless); 0: never adapts
  Interval box{1, 1};             // theta_q and theta_b, x nominal
  Interval lag_box{0, 0};         // s: the spool's lag behind the model's, theta_l T / theta_q
  double min_opening = 0;         // filtered |x_v| below which the estimate holds
};

class PressureLoopGainEstimator {
 public:
  // On the controller's nominal valve, chambers and spool (d x_v/dt = w, dw/dt = omega^2 (u /
  // u_max - x_v) - 2 zeta omega w).
  PressureLoopGainEstimator(const PressureGainEstimatorSettings& settings,
                            const HydraulicDesign& design, const SpoolDesign& spool,
                            double period_s);

  // At t_k, before the command: the measured p_L (Pa) and y (m); `adapt` false while the last
  // command saturated or the load is near an end stop. Advances the filters and, when allowed,
  // theta.
  template <typename S>
  void Observe(const S& p_l, const S& y, bool adapt);
  // After the command: the voltage u_k (clamped, V) and p_L at t_k (Pa) make the flow
  // regressor of the period; the nominal spool advances over it.
  template <typename S>
  void Command(const S& u, const S& p_l);
  void Reset();

  // theta_q: the loop's gain (beta K_v) over the nominal one.
  double gain_ratio() const { return theta_[kGain]; }
  // theta_b: beta over the nominal.
  double bulk_ratio() const { return theta_[kBulk]; }
  // The spool's lag behind the model's, s: theta_l T / theta_q.
  double lag() const { return theta_[kLag] / theta_[kGain] * period_; }
  // What the chamber model, on the estimates, says p_L rose over the period the last Observe
  // ended (Pa): pressure_scale theta' Phi; 0 at the first.
  double predicted_rise() const { return predicted_rise_; }

 private:
  static constexpr int kGain = 0, kLag = 1, kBulk = 2, kParameters = 3;
  using Vector = std::array<double, kParameters>;
  using Matrix = std::array<Vector, kParameters>;

  // `candidate` (the RLS step) projected onto the box in P^-1's metric.
  Vector ProjectOntoBox(const Vector& candidate) const;

  PressureGainEstimatorSettings settings_;
  HydraulicDesign design_;
  double period_;
  double c_;               // exp(-lambda T)
  double forgetting_;      // exp(-T / forgetting_time)
  double pressure_scale_;  // Pa: 2 beta* K_v* sqrt(p_S/2) T / V0, p_L's rise in a period at
                           // full opening; the regressors are in this unit
  double rate_scale_;      // 2 beta* / V0 T / pressure_scale, per m^3/s
  double min_drop_;        // Pa, as ValveFlowInverse
  // The spool over one period, exact for u held: [x_v, w, int x_v dt]_k+1 = a [x_v, w] + b u.
  double spool_a_[3][2];
  double spool_b_[3];

  Interval box_[kParameters];

  Vector theta_;               // [theta_q, theta_l, theta_b]
  Matrix p_;                   // covariance
  double spool_[2] = {0, 0};   // x_v, w (1/s) of the nominal spool
  Vector phi_{};               // Phi_k-1, in pressure_scale
  Vector psi_{};               // filtered Phi
  double last_flow_ = 0;       // the flow regressor of the period before
  double p_l_mean_ = 0;        // filtered p_L, Pa
  double last_p_l_ = 0;        // p_L,k-1, Pa
  double last_y_ = 0;          // y_k-1, m
  double opening_ = 0;         // filtered |x_v| over the period
  double predicted_rise_ = 0;  // Pa
  bool first_ = true;
};

}  // namespace nhms
