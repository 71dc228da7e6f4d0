#include "nhms/control/pressure_loop_gain_estimator.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <limits>

namespace nhms {

// Where |p_L| nears p_S the flow per unit opening goes to zero: the drop is held at 1 % of p_S,
// as the valve's inverse does (valve_flow_inverse.cc).
constexpr double kMinDropShare = 0.01;

PressureLoopGainEstimator::PressureLoopGainEstimator(const PressureGainEstimatorSettings& settings,
                                                     const HydraulicDesign& design,
                                                     const SpoolDesign& spool, double period_s)
    : settings_(settings),
      design_(design),
      period_(period_s),
      c_(std::exp(-settings.filter_rate * period_s)),
      forgetting_(std::exp(-period_s / settings.forgetting_time)),
      min_drop_(kMinDropShare * design.supply_pressure) {
  const double stiffness = 2 * design.bulk_modulus / design.volume;  // Pa/m^3
  pressure_scale_ =
      stiffness * design.flow_gain * std::sqrt(design.supply_pressure / 2) * period_s;
  rate_scale_ = stiffness * period_s / pressure_scale_;
  // exp(M T) of the spool with its position's integral and the held input appended:
  // state [x_v, w, X, u], dX/dt = x_v.
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 1) = 1;
  m(1, 0) = -spool.omega * spool.omega;
  m(1, 1) = -2 * spool.zeta * spool.omega;
  m(1, 3) = spool.omega * spool.omega / design.u_max;
  m(2, 0) = 1;
  const Eigen::Matrix4d transition = (m * period_s).exp();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 2; ++j) spool_a_[i][j] = transition(i, j);
    spool_b_[i] = transition(i, 3);
  }
  Reset();
}

void PressureLoopGainEstimator::Reset() {
  theta_ = {1, 1};
  const double p0 = settings_.initial_covariance;
  p_ = {{{p0, 0}, {0, p0}}};
  spool_[0] = spool_[1] = 0;
  phi_ = psi_ = {0, 0};
  p_l_mean_ = last_p_l_ = last_y_ = 0;
  opening_ = 0;
  first_ = true;
}

template <typename S>
void PressureLoopGainEstimator::Observe(const S& p_l, const S& y, bool adapt) {
  // The filters' states start at the first sample: no step into them.
  if (first_) {
    p_l_mean_ = last_p_l_ = ValueOf(p_l);
    last_y_ = ValueOf(y);
  }
  // The load and leakage flow over the period just ended: A (y_k - y_k-1) is the exact integral
  // of A v, the leakage takes p_L's mean over the period.
  if (!first_) {
    phi_[1] = ValueOf(-rate_scale_ * (design_.area / period_ * (y - last_y_) +
                                      design_.leakage * 0.5 * (p_l + last_p_l_)));
  }
  first_ = false;
  const double c = c_;
  // (1 - c) / (1 - c z^-1) on both sides of p_L,k - p_L,k-1 = theta' Phi_k-1:
  // y_k = (1 - c) (p_L,k - mean_k), mean_k = c mean_k-1 + (1 - c) p_L,k-1.
  const S mean = c * S(p_l_mean_) + (1 - c) * S(last_p_l_);
  p_l_mean_ = ValueOf(mean);
  const S rise = (1 - c) * (p_l - mean) / pressure_scale_;
  const S psi0 = c * S(psi_[0]) + (1 - c) * S(phi_[0]);
  const S psi1 = c * S(psi_[1]) + (1 - c) * S(phi_[1]);
  psi_ = {ValueOf(psi0), ValueOf(psi1)};
  last_p_l_ = ValueOf(p_l);
  last_y_ = ValueOf(y);

  if (!adapt || settings_.initial_covariance == 0 || opening_ < settings_.min_opening) return;
  // RLS with forgetting: K = P psi / (f + psi' P psi), theta += K (y - psi' theta),
  // P = (P - K psi' P) / f, its trace capped at P_0's (no wind-up while the excitation is
  // poor).
  const auto& P = p_;
  const S p_psi0 = P[0][0] * psi0 + P[0][1] * psi1;
  const S p_psi1 = P[1][0] * psi0 + P[1][1] * psi1;
  const S denominator = forgetting_ + psi0 * p_psi0 + psi1 * p_psi1;
  const S k0 = p_psi0 / denominator, k1 = p_psi1 / denominator;
  const S error = rise - (psi0 * theta_[0] + psi1 * theta_[1]);
  theta_ = ProjectOntoBox({ValueOf(theta_[0] + k0 * error), ValueOf(theta_[1] + k1 * error)});
  const double f = forgetting_;
  std::array<std::array<double, 2>, 2> next = {
      {{ValueOf((P[0][0] - k0 * p_psi0) / f), ValueOf((P[0][1] - k0 * p_psi1) / f)},
       {ValueOf((P[1][0] - k1 * p_psi0) / f), ValueOf((P[1][1] - k1 * p_psi1) / f)}}};
  const double trace = next[0][0] + next[1][1];
  const double cap = 2 * settings_.initial_covariance;
  if (trace > cap) {
    for (auto& row : next) {
      for (double& x : row) x *= cap / trace;
    }
  }
  p_ = next;
}

template <typename S>
void PressureLoopGainEstimator::Command(const S& u, const S& p_l) {
  using std::fabs;
  using std::sqrt;
  const S x_v = spool_a_[0][0] * S(spool_[0]) + spool_a_[0][1] * S(spool_[1]) + spool_b_[0] * u;
  const S w = spool_a_[1][0] * S(spool_[0]) + spool_a_[1][1] * S(spool_[1]) + spool_b_[1] * u;
  // int x_v dt over the period, in periods: the mean opening.
  const S opening =
      (spool_a_[2][0] * S(spool_[0]) + spool_a_[2][1] * S(spool_[1]) + spool_b_[2] * u) / period_;
  spool_[0] = ValueOf(x_v);
  spool_[1] = ValueOf(w);
  // What the lands pass of it: nothing within the overlap.
  const double overlap = design_.overlap;
  const S open = opening > overlap ? opening - overlap
                                   : (opening < -overlap ? opening + overlap : S(0.0));
  // Flow into chamber A (opening > 0) drops p_S - p_L across the lands, out of it p_S + p_L;
  // in units of the drop at p_L = 0.
  const S drop = opening >= 0.0 ? design_.supply_pressure - p_l : design_.supply_pressure + p_l;
  const S root = sqrt(std::max<S>(drop, min_drop_) / design_.supply_pressure);
  phi_[0] = ValueOf(open * root);
  opening_ = ValueOf(c_ * opening_ + (1 - c_) * fabs(open));
}

std::array<double, 2> PressureLoopGainEstimator::ProjectOntoBox(
    const std::array<double, 2>& candidate) const {
  const Interval& box = settings_.box;
  if (box.Contains(candidate[0]) && box.Contains(candidate[1])) return candidate;
  // The point of the box nearest in (theta - candidate)' P^-1 (theta - candidate): on one of
  // the four edges, where the quadratic in the free coordinate has its minimum at the
  // conditional shift P_ji / P_ii (bound - candidate_i), clamped to the edge.
  const double det = p_[0][0] * p_[1][1] - p_[0][1] * p_[1][0];
  const double inverse[2][2] = {{p_[1][1] / det, -p_[0][1] / det},
                                {-p_[1][0] / det, p_[0][0] / det}};
  std::array<double, 2> best = candidate;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    const int j = 1 - i;
    for (double bound : {box.lower, box.upper}) {
      std::array<double, 2> edge;
      edge[i] = bound;
      edge[j] = box.Project(candidate[j] + p_[j][i] / p_[i][i] * (bound - candidate[i]));
      const double d0 = edge[0] - candidate[0], d1 = edge[1] - candidate[1];
      const double distance = d0 * (inverse[0][0] * d0 + inverse[0][1] * d1) +
                              d1 * (inverse[1][0] * d0 + inverse[1][1] * d1);
      if (distance < best_distance) {
        best_distance = distance;
        best = edge;
      }
    }
  }
  return best;
}

template void PressureLoopGainEstimator::Observe(const double&, const double&, bool);
template void PressureLoopGainEstimator::Observe(const CountingScalar&, const CountingScalar&,
                                                 bool);
template void PressureLoopGainEstimator::Command(const double&, const double&);
template void PressureLoopGainEstimator::Command(const CountingScalar&, const CountingScalar&);

}  // namespace nhms
