#include "nhms/control/backstepping_controller.h"

#include <cmath>

#include "nhms/control/op_count.h"

namespace nhms {
namespace {

// x(T) of dx/dt = f - r x, with f and r >= 0 held over T: exp(-r T) x + (1 - exp(-r T)) / r f.
template <typename S>
S ExactRelaxationStep(const S& x, const S& r, const S& f, double period) {
  using std::exp;
  using std::expm1;
  const S decay = exp(-r * period);
  const S gain = r > 0.0 ? S(-expm1(-r * period) / r) : S(period);
  return decay * x + gain * f;
}

}  // namespace

BacksteppingEstimates BacksteppingEstimates::Prior(const LoadModel& m) {
  BacksteppingEstimates e;
  e.theta = {-m.stiffness / m.mass, -(m.damping + m.sigma1 + m.sigma2) / m.mass};
  e.rho = m.mass / m.area;
  e.beta0 = m.sigma0 / m.mass;
  e.beta1 = m.sigma1 / m.mass;
  return e;
}

BacksteppingController::BacksteppingController(const LoadModel& model,
                                               const BacksteppingGains& gains,
                                               const EstimateBounds& bounds, Friction friction,
                                               double period_s)
    : model_(model), gains_(gains), bounds_(bounds), friction_(friction), period_(period_s) {
  Reset();
}

void BacksteppingController::Reset() {
  const BacksteppingEstimates prior = BacksteppingEstimates::Prior(model_);
  theta_hat_ = prior.theta;
  rho_hat_ = prior.rho;
  beta0_hat_ = prior.beta0;
  beta1_hat_ = prior.beta1;
  zf0_hat_ = zf1_hat_ = 0.0;
}

template <typename S>
S BacksteppingController::Update(const SensorSample& sensor, const Reference& ref, bool adapt,
                                 ControllerState* state) {
  using std::exp;
  using std::fabs;
  const S x1 = sensor.y, x2 = sensor.v;
  const bool lugre = friction_ == Friction::kLuGre;

  // g = G(x2) / sigma_0 (m) and r_g = |x2| / g (1/s), the bristle relaxation rate.
  const S g = (model_.f_coulomb + (model_.f_static - model_.f_coulomb) *
                                      exp(-fabs(x2) / model_.v_stribeck)) /
              model_.sigma0;
  const S r_g = fabs(x2) / g;

  const S z1 = x1 - ref.y;
  const S alpha1 = -gains_.l1 * z1;
  const S z2 = x2 - ref.dy - alpha1;
  const S dalpha1 = -gains_.l1 * (x2 - ref.dy);
  S alpha2 = -z1 - gains_.l2 * z2 - (x1 * theta_hat_[0] + x2 * theta_hat_[1]) + dalpha1;
  if (lugre) alpha2 += beta0_hat_ * S(zf0_hat_) - r_g * beta1_hat_ * zf1_hat_;
  const S demand = alpha2 + ref.ddy;  // desired acceleration, m/s^2
  const S p_l_desired = rho_hat_ * demand;

  if (state) {
    state->z1 = ValueOf(z1);
    state->z2 = ValueOf(z2);
    state->theta_hat = theta_hat_;
    state->rho_hat = rho_hat_;
    state->beta0_hat = lugre ? beta0_hat_ : 0.0;
    state->beta1_hat = lugre ? beta1_hat_ : 0.0;
    state->zf0_hat = lugre ? zf0_hat_ : 0.0;
    state->zf1_hat = lugre ? zf1_hat_ : 0.0;
    state->p_l_desired = ValueOf(p_l_desired);
  }

  // Update laws (seed eqs. 15-20), all right-hand sides at t_k, each estimate projected.
  const double T = period_;
  adapt = adapt && fabs(x1) <= bounds_.adaptation_stroke;
  if (adapt) {
    theta_hat_[0] = bounds_.theta[0].Project(
        ValueOf(theta_hat_[0] + T * gains_.gamma_theta[0] * x1 * z2));
    theta_hat_[1] = bounds_.theta[1].Project(
        ValueOf(theta_hat_[1] + T * gains_.gamma_theta[1] * x2 * z2));
    rho_hat_ = bounds_.rho.Project(ValueOf(rho_hat_ - T * gains_.gamma_rho * demand * z2));
  }
  if (lugre) {
    if (adapt) {
      beta0_hat_ = bounds_.beta0.Project(
          ValueOf(beta0_hat_ - T * gains_.gamma_beta0 * S(zf0_hat_) * z2));
      beta1_hat_ = bounds_.beta1.Project(
          ValueOf(beta1_hat_ + T * gains_.gamma_beta1 * S(zf1_hat_) * r_g * z2));
    }
    zf0_hat_ = ValueOf(ExactRelaxationStep<S>(zf0_hat_, r_g, x2 - z2, T));
    zf1_hat_ = ValueOf(ExactRelaxationStep<S>(zf1_hat_, r_g, x2 + r_g * z2, T));
  }
  return p_l_desired;
}

template double BacksteppingController::Update(const SensorSample&, const Reference&, bool,
                                               ControllerState*);
template CountingScalar BacksteppingController::Update(const SensorSample&, const Reference&,
                                                       bool, ControllerState*);

}  // namespace nhms
