#include "nhms/control/full_backstepping_controller.h"

#include <algorithm>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "nhms/control/full_backstepping_law.h"
#include "nhms/control/op_count.h"

namespace nhms {

FullBacksteppingController::FullBacksteppingController(const FullBacksteppingSettings& settings)
    : settings_(settings) {
  // exp([[A, B], [0, 0]] T) = [[Ad, Bd], [0, 1]] for the spool x' = A x + B u,
  // A = [[0, 1], [-w^2, -2 zeta w]], B = [0, w^2 / u_max].
  const FullBacksteppingParameters& p = settings_.law;
  Eigen::Matrix3d augmented = Eigen::Matrix3d::Zero();
  augmented(0, 1) = 1;
  augmented(1, 0) = -p.omega * p.omega;
  augmented(1, 1) = -2 * p.zeta * p.omega;
  augmented(1, 2) = p.omega * p.omega / p.u_max;
  const Eigen::Matrix3d transition = (augmented * settings_.period).exp();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) spool_a_[i][j] = transition(i, j);
    spool_b_[i] = transition(i, 2);
  }
  Reset();
}

const std::string& FullBacksteppingController::name() const {
  static const std::string kName = "bs2";
  return kName;
}

void FullBacksteppingController::Reset() {
  theta_hat_ = settings_.theta_prior;
  spool_[0] = spool_[1] = 0.0;
  state_ = ControllerState{};
}

ControlOutput FullBacksteppingController::Update(const SensorSample& sensor,
                                                 const Reference& reference) {
  return UpdateOn<double>(sensor, reference);
}

ControlOutput FullBacksteppingController::CountedUpdate(const SensorSample& sensor,
                                                        const Reference& reference) {
  return UpdateOn<CountingScalar>(sensor, reference);
}

template <typename S>
ControlOutput FullBacksteppingController::UpdateOn(const SensorSample& sensor,
                                                   const Reference& ref) {
  using std::fabs;
  const FullBacksteppingParameters& p = settings_.law;
  // The flow's sqrt(p_S - sign(x_v) p_L) needs |p_L| < p_S; a measured p_L beyond 0.9 p_S is
  // taken at that limit (the valve can give no flow there anyway).
  const double p_l_limit = 0.9 * p.p_s;
  const S x[5] = {sensor.y, sensor.v,
                  std::clamp<S>(S(sensor.p_a) - S(sensor.p_b), -p_l_limit, p_l_limit), spool_[0],
                  spool_[1]};
  const S r[6] = {ref.y, ref.dy, ref.ddy, ref.higher[0], ref.higher[1], ref.higher[2]};
  const FullBacksteppingTerms<S> law = FullBacksteppingLaw<S>(p, x, r, S(theta_hat_));

  const S u = std::clamp<S>(law.u, -p.u_max, p.u_max);
  const bool saturated = law.u > p.u_max || law.u < -p.u_max;

  state_.t = sensor.t;
  state_.reference = ref;
  state_.z1 = ValueOf(law.z[0]);
  state_.z2 = ValueOf(law.z[1]);
  state_.theta_hat = {-theta_hat_, 0.0};  // the CASC convention: theta_hat[0] = -k/M
  state_.p_l_desired = ValueOf(law.alpha[1]);
  state_.u = ValueOf(u);

  const double T = settings_.period;
  if (!saturated && fabs(x[0]) <= settings_.adaptation_stroke) {
    theta_hat_ = settings_.theta_box.Project(ValueOf(theta_hat_ + T * law.theta_rate));
  }
  const S x4 = spool_a_[0][0] * x[3] + spool_a_[0][1] * x[4] + spool_b_[0] * u;
  const S x5 = spool_a_[1][0] * x[3] + spool_a_[1][1] * x[4] + spool_b_[1] * u;
  spool_[0] = ValueOf(x4);
  spool_[1] = ValueOf(x5);
  return {state_.u, state_.p_l_desired};
}

}  // namespace nhms
