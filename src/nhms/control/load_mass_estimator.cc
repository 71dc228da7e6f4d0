#include "nhms/control/load_mass_estimator.h"

#include <algorithm>
#include <cmath>

#include "nhms/control/forgetting_least_squares.h"

namespace nhms {

// P_0 on the normalised parameters; its trace is capped at kParameters times it (no wind-up
// while the load stands still and nothing excites the fit).
constexpr double kInitialCovariance = 1;

LoadMassEstimator::LoadMassEstimator(const LoadMassEstimatorSettings& settings,
                                     const LoadModel& design, double period_s)
    : settings_(settings),
      design_(design),
      period_(period_s),
      forgetting_(std::exp(-period_s / settings.forgetting_time)),
      scale_{design.mass, design.stiffness, design.damping + design.sigma1 + design.sigma2,
             design.f_coulomb} {
  Reset();
}

void LoadMassEstimator::Reset() {
  position_ = force_ = friction_ = Filtered{};
  theta_.fill(1);
  for (int i = 0; i < kParameters; ++i) {
    covariance_[i].fill(0);
    covariance_[i][i] = kInitialCovariance;
  }
  first_ = true;
}

template <typename S>
S LoadMassEstimator::SecondDerivative(const Filtered& f, const S& input) const {
  const double lambda = settings_.filter_rate;
  return lambda * lambda * (input - f.value) - 2 * lambda * f.rate;
}

template <typename S>
void LoadMassEstimator::Advance(Filtered* f, const S& second) const {
  f->value += period_ * f->rate;
  f->rate = ValueOf(f->rate + period_ * second);
}

template <typename S>
void LoadMassEstimator::Update(const S& y, const S& v, const S& p_l, bool adapt) {
  using std::tanh;
  const S force = design_.area * p_l;
  const S friction = tanh(v / design_.v_stribeck);
  if (first_) {
    // The filters start where the signals are: no step into them.
    first_ = false;
    position_.value = ValueOf(y);
    force_.value = ValueOf(force);
    friction_.value = ValueOf(friction);
  }
  // The regressors at t_k: the filtered acceleration, position, velocity and friction sign; the
  // filtered force is what they explain.
  const S acceleration = SecondDerivative(position_, y);
  const std::array<S, kParameters> phi = {acceleration, S(position_.value), S(position_.rate),
                                          S(friction_.value)};
  const S filtered_force(force_.value);
  Advance(&position_, acceleration);
  Advance(&force_, SecondDerivative(force_, force));
  Advance(&friction_, SecondDerivative(friction_, friction));
  if (!adapt) return;
  std::array<S, kParameters> scaled;
  for (int i = 0; i < kParameters; ++i) scaled[i] = phi[i] * scale_[i];
  const LeastSquaresStep<kParameters> step = ForgettingLeastSquaresStep<S, kParameters>(
      theta_, covariance_, scaled, filtered_force, forgetting_, kParameters * kInitialCovariance);
  theta_ = step.theta;
  covariance_ = step.covariance;
  theta_[kMass] = std::clamp(theta_[kMass], kLowest, kHighest);
}

template void LoadMassEstimator::Update(const double&, const double&, const double&, bool);
template void LoadMassEstimator::Update(const CountingScalar&, const CountingScalar&,
                                        const CountingScalar&, bool);

}  // namespace nhms
