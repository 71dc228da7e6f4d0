#pragma once
// One step of recursive least squares with exponential forgetting, the estimators' common core
// (pressure_loop_gain_estimator.h, load_mass_estimator.h): for target = phi' theta + noise,
//
//     K = P phi / (f + phi' P phi),   theta+ = theta + K (target - phi' theta),
//     P+ = (P - K phi' P) / f,        its trace capped (no wind-up while nothing excites it).
//
// The caller keeps theta and P and decides what to do with the step (project theta onto a box,
// clamp one coordinate). On the scalar S: double, or CountingScalar for the cost count.

#include <array>
#include <cstddef>

#include "nhms/control/op_count.h"

namespace nhms {

template <std::size_t N>
struct LeastSquaresStep {
  std::array<double, N> theta;                      // theta+, before any constraint
  std::array<std::array<double, N>, N> covariance;  // P+
};

template <typename S, std::size_t N>
LeastSquaresStep<N> ForgettingLeastSquaresStep(const std::array<double, N>& theta,
                                               const std::array<std::array<double, N>, N>& p,
                                               const std::array<S, N>& phi, const S& target,
                                               double forgetting, double trace_cap) {
  std::array<S, N> p_phi;
  S denominator(forgetting);
  S error = target;
  for (std::size_t i = 0; i < N; ++i) {
    p_phi[i] = S(0.0);
    for (std::size_t j = 0; j < N; ++j) p_phi[i] += p[i][j] * phi[j];
    denominator += phi[i] * p_phi[i];
    error -= phi[i] * theta[i];
  }
  LeastSquaresStep<N> step;
  std::array<S, N> gain;
  for (std::size_t i = 0; i < N; ++i) {
    gain[i] = p_phi[i] / denominator;
    step.theta[i] = ValueOf(theta[i] + gain[i] * error);
  }
  double trace = 0;
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = 0; j < N; ++j) {
      step.covariance[i][j] = ValueOf((p[i][j] - gain[i] * p_phi[j]) / forgetting);
    }
    trace += step.covariance[i][i];
  }
  if (trace > trace_cap) {
    for (auto& row : step.covariance) {
      for (double& x : row) x *= trace_cap / trace;
    }
  }
  return step;
}

}  // namespace nhms
