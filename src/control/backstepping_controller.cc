#include "control/backstepping_controller.h"

#include <cmath>

namespace nhms {
namespace {

// x(T) of dx/dt = f - r x, with f and r >= 0 held over T: exp(-r T) x + (1 - exp(-r T)) / r f.
double ExactRelaxationStep(double x, double r, double f, double period) {
  const double decay = std::exp(-r * period);
  const double gain = r > 0.0 ? -std::expm1(-r * period) / r : period;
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

double BacksteppingController::Update(const SensorSample& sensor, const Reference& ref,
                                      bool adapt, ControllerState* state) {
  const double x1 = sensor.y, x2 = sensor.v;
  const bool lugre = friction_ == Friction::kLuGre;

  // g = G(x2) / sigma_0 (m) and r_g = |x2| / g (1/s), the bristle relaxation rate.
  const double g = (model_.f_coulomb + (model_.f_static - model_.f_coulomb) *
                                           std::exp(-std::fabs(x2) / model_.v_stribeck)) /
                   model_.sigma0;
  const double r_g = std::fabs(x2) / g;

  const double z1 = x1 - ref.y;
  const double alpha1 = -gains_.l1 * z1;
  const double z2 = x2 - ref.dy - alpha1;
  const double dalpha1 = -gains_.l1 * (x2 - ref.dy);
  double alpha2 = -z1 - gains_.l2 * z2 - (x1 * theta_hat_[0] + x2 * theta_hat_[1]) + dalpha1;
  if (lugre) alpha2 += beta0_hat_ * zf0_hat_ - r_g * beta1_hat_ * zf1_hat_;
  const double demand = alpha2 + ref.ddy;  // desired acceleration, m/s^2
  const double p_l_desired = rho_hat_ * demand;

  if (state) {
    state->z1 = z1;
    state->z2 = z2;
    state->theta_hat = theta_hat_;
    state->rho_hat = rho_hat_;
    state->beta0_hat = lugre ? beta0_hat_ : 0.0;
    state->beta1_hat = lugre ? beta1_hat_ : 0.0;
    state->zf0_hat = lugre ? zf0_hat_ : 0.0;
    state->zf1_hat = lugre ? zf1_hat_ : 0.0;
    state->p_l_desired = p_l_desired;
  }

  // Update laws (seed eqs. 15-20), all right-hand sides at t_k, each estimate projected.
  const double T = period_;
  adapt = adapt && std::fabs(x1) <= bounds_.adaptation_stroke;
  if (adapt) {
    theta_hat_[0] = bounds_.theta[0].Project(theta_hat_[0] + T * gains_.gamma_theta[0] * x1 * z2);
    theta_hat_[1] = bounds_.theta[1].Project(theta_hat_[1] + T * gains_.gamma_theta[1] * x2 * z2);
    rho_hat_ = bounds_.rho.Project(rho_hat_ - T * gains_.gamma_rho * demand * z2);
  }
  if (lugre) {
    if (adapt) {
      beta0_hat_ = bounds_.beta0.Project(beta0_hat_ - T * gains_.gamma_beta0 * zf0_hat_ * z2);
      beta1_hat_ = bounds_.beta1.Project(beta1_hat_ + T * gains_.gamma_beta1 * zf1_hat_ * r_g * z2);
    }
    zf0_hat_ = ExactRelaxationStep(zf0_hat_, r_g, x2 - z2, T);
    zf1_hat_ = ExactRelaxationStep(zf1_hat_, r_g, x2 + r_g * z2, T);
  }
  return p_l_desired;
}

}  // namespace nhms
