#pragma once
// The load's mass from the measured load pressure (docs/control.md "A heavy load"), for casc-ff's
// L2 schedule. The outer loop's rho_hat cannot tell a heavy load: its update law regresses on
// p_Ld, which the inner loop follows late, and its box stops it near the model's M/A. Here the
// load's equation of motion on the measured p_L,
//
//     A p_L = M a + k y + d v + F_c tanh(v / v_s),
//
// both sides through the same filter lambda^2 / (s + lambda)^2 (so a is the filtered position's
// second derivative, never a differenced measurement), is fitted by recursive least squares with
// exponential forgetting, the four parameters normalised by the controller's model (A, M, k, the
// viscous damping d + sigma_1 + sigma_2, F_c and v_s are the model's). It holds while the valve
// saturates (the law's pause).

#include <array>

#include "nhms/control/load_model.h"
#include "nhms/control/op_count.h"

namespace nhms {

struct LoadMassEstimatorSettings {
  double filter_rate = 0;      // lambda, 1/s
  double forgetting_time = 0;  // s: the forgetting factor is exp(-T / forgetting_time)
};

class LoadMassEstimator {
 public:
  LoadMassEstimator(const LoadMassEstimatorSettings& settings, const LoadModel& design,
                    double period_s);

  void Reset();
  // At t_k: the measured y (m), v (m/s) and p_L (Pa); `adapt` false while the last command
  // saturated.
  template <typename S>
  void Update(const S& y, const S& v, const S& p_l, bool adapt);
  // M_hat / M*, within [kLowest, kHighest].
  double mass_ratio() const { return theta_[kMass]; }

  static constexpr double kLowest = 0.1, kHighest = 10;

 private:
  static constexpr int kMass = 0, kStiffness = 1, kDamping = 2, kFriction = 3, kParameters = 4;
  using Vector = std::array<double, kParameters>;

  // One signal through lambda^2 / (s + lambda)^2, Euler-stepped: its value and rate at t_k, and
  // from them and the input at t_k its second derivative there.
  struct Filtered {
    double value = 0, rate = 0;
  };
  template <typename S>
  S SecondDerivative(const Filtered& f, const S& input) const;
  template <typename S>
  void Advance(Filtered* f, const S& second) const;

  LoadMassEstimatorSettings settings_;
  LoadModel design_;
  double period_;
  double forgetting_;
  Vector scale_;  // N per unit regressor: M* (m/s^2), k* (m), d* (m/s), F_c* (1)

  Filtered position_, force_, friction_;
  Vector theta_;                                // normalised by the model: 1 is the model's
  std::array<Vector, kParameters> covariance_;  // P
  bool first_ = true;
};

}  // namespace nhms
