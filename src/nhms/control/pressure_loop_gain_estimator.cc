#include "nhms/control/pressure_loop_gain_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "nhms/control/forgetting_least_squares.h"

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
      min_drop_(kMinDropShare * design.supply_pressure),
      box_{settings.box,
           // theta_l = theta_q lag / T: the lag's box times theta_q's widest reach.
           Interval{std::min(settings.lag_box.lower * settings.box.upper, 0.0) / period_s,
                    settings.lag_box.upper * settings.box.upper / period_s},
           settings.box} {
  const double stiffness = 2 * design.bulk_modulus / design.volume;  // Pa/m^3
  pressure_scale_ = stiffness * design.flow_gain * std::sqrt(design.supply_pressure / 2) * period_s;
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
  theta_ = {1, 0, 1};
  for (int i = 0; i < kParameters; ++i) {
    for (int j = 0; j < kParameters; ++j) p_[i][j] = i == j ? settings_.initial_covariance : 0;
  }
  spool_[0] = spool_[1] = 0;
  phi_ = psi_ = {0, 0, 0};
  last_flow_ = 0;
  p_l_mean_ = last_p_l_ = last_y_ = 0;
  opening_ = 0;
  predicted_rise_ = 0;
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
  predicted_rise_ = 0;
  if (!first_) {
    phi_[kBulk] = ValueOf(-rate_scale_ * (design_.area / period_ * (y - last_y_) +
                                          design_.leakage * 0.5 * (p_l + last_p_l_)));
    for (int i = 0; i < kParameters; ++i) predicted_rise_ += pressure_scale_ * theta_[i] * phi_[i];
  }
  first_ = false;
  const double c = c_;
  // (1 - c) / (1 - c z^-1) on both sides of p_L,k - p_L,k-1 = theta' Phi_k-1:
  // y_k = (1 - c) (p_L,k - mean_k), mean_k = c mean_k-1 + (1 - c) p_L,k-1.
  const S mean = c * S(p_l_mean_) + (1 - c) * S(last_p_l_);
  p_l_mean_ = ValueOf(mean);
  const S rise = (1 - c) * (p_l - mean) / pressure_scale_;
  std::array<S, kParameters> psi;
  for (int i = 0; i < kParameters; ++i) {
    psi[i] = c * S(psi_[i]) + (1 - c) * S(phi_[i]);
    psi_[i] = ValueOf(psi[i]);
  }
  last_p_l_ = ValueOf(p_l);
  last_y_ = ValueOf(y);

  if (!adapt || settings_.initial_covariance == 0 || opening_ < settings_.min_opening) return;
  // RLS with forgetting (forgetting_least_squares.h) on y = psi' theta, the trace capped at P_0's.
  const LeastSquaresStep<kParameters> step = ForgettingLeastSquaresStep<S, kParameters>(
      theta_, p_, psi, rise, forgetting_, kParameters * settings_.initial_covariance);
  // Projected in the metric of the P the step was taken with.
  theta_ = ProjectOntoBox(step.theta);
  p_ = step.covariance;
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
  const S open =
      opening > overlap ? opening - overlap : (opening < -overlap ? opening + overlap : S(0.0));
  // Flow into chamber A (opening > 0) drops p_S - p_L across the lands, out of it p_S + p_L;
  // in units of the drop at p_L = 0.
  const S drop = opening >= 0.0 ? design_.supply_pressure - p_l : design_.supply_pressure + p_l;
  const S root = sqrt(std::max<S>(drop, min_drop_) / design_.supply_pressure);
  const S flow = open * root;
  // The change of the flow over the period: a spool slower than the model's by delta passes
  // about flow - (delta / T) change, the lag term.
  phi_[kLag] = ValueOf(S(last_flow_) - flow);
  phi_[kGain] = ValueOf(flow);
  last_flow_ = ValueOf(flow);
  opening_ = ValueOf(c_ * opening_ + (1 - c_) * fabs(open));
}

PressureLoopGainEstimator::Vector PressureLoopGainEstimator::ProjectOntoBox(
    const Vector& candidate) const {
  const auto inside = [&](const Vector& theta) {
    for (int i = 0; i < kParameters; ++i) {
      if (!box_[i].Contains(theta[i])) return false;
    }
    return true;
  };
  if (inside(candidate)) return candidate;
  // The point of the box nearest in (theta - candidate)' P^-1 (theta - candidate), a convex
  // quadratic programme: for every choice of coordinates held on a face (lower or upper) the
  // others take their conditional minimum, candidate_F + P_FH P_HH^-1 (bound_H - candidate_H);
  // the nearest of the choices that land inside is the projection.
  Eigen::Matrix<double, kParameters, kParameters> p;
  for (int i = 0; i < kParameters; ++i) {
    for (int j = 0; j < kParameters; ++j) p(i, j) = p_[i][j];
  }
  const Eigen::Matrix<double, kParameters, kParameters> information = p.inverse();
  Vector best = candidate;
  double best_distance = std::numeric_limits<double>::infinity();
  int choices = 1;
  for (int i = 0; i < kParameters; ++i) choices *= 3;
  for (int choice = 1; choice < choices; ++choice) {
    // Coordinate i: free (0), on its lower face (1) or its upper face (2).
    std::array<int, kParameters> face, held, free;
    int n_held = 0, n_free = 0;
    for (int i = 0, code = choice; i < kParameters; ++i, code /= 3) {
      face[i] = code % 3;
      if (face[i] == 0) {
        free[n_free++] = i;
      } else {
        held[n_held++] = i;
      }
    }
    Vector theta = candidate;
    double shift[kParameters];
    for (int h = 0; h < n_held; ++h) {
      const int i = held[h];
      theta[i] = face[i] == 1 ? box_[i].lower : box_[i].upper;
      shift[h] = theta[i] - candidate[i];
    }
    // P_HH^-1 shift for one or two held coordinates (with three none is free).
    double solved[2] = {0, 0};
    if (n_held == 1) {
      solved[0] = shift[0] / p_[held[0]][held[0]];
    } else if (n_held == 2) {
      const double a = p_[held[0]][held[0]], b = p_[held[0]][held[1]];
      const double c = p_[held[1]][held[0]], d = p_[held[1]][held[1]];
      const double det_hh = a * d - b * c;
      solved[0] = (d * shift[0] - b * shift[1]) / det_hh;
      solved[1] = (a * shift[1] - c * shift[0]) / det_hh;
    }
    for (int f = 0; f < n_free; ++f) {
      double moved = 0;
      for (int h = 0; h < n_held && h < 2; ++h) moved += p_[free[f]][held[h]] * solved[h];
      theta[free[f]] = candidate[free[f]] + moved;
    }
    if (!inside(theta)) continue;
    Eigen::Matrix<double, kParameters, 1> d;
    for (int i = 0; i < kParameters; ++i) d(i) = theta[i] - candidate[i];
    const double distance = d.dot(information * d);
    if (distance < best_distance) {
      best_distance = distance;
      best = theta;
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
