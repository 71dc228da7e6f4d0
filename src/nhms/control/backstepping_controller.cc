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
    : model_(model),
      gains_(gains),
      bounds_(bounds),
      friction_(friction),
      period_(period_s),
      hold_(gains.rest_hold) {
  Reset();
}

void BacksteppingController::Reset() {
  l1_ = gains_.l1;
  l2_ = gains_.l2;
  hold_.Reset();
  last_y_ = 0;
  first_ = true;
  const BacksteppingEstimates prior = BacksteppingEstimates::Prior(model_);
  estimates_ = OuterLoopEstimates{};
  estimates_.theta = prior.theta;
  estimates_.rho = prior.rho;
  estimates_.beta0 = prior.beta0;
  estimates_.beta1 = prior.beta1;
}

SensorSample BacksteppingController::AtRest(const SensorSample& sensor) const {
  SensorSample at_rest = sensor;
  const double share = gains_.rest_hold.difference_velocity;
  if (hold_.settled() && !first_ && share > 0) {
    at_rest.v = (1 - share) * sensor.v + share * (sensor.y - last_y_) / period_;
  }
  return at_rest;
}

void BacksteppingController::ScheduleOn(double bulk_ratio, double mass_ratio) {
  if (gains_.l1_schedule) l1_ = gains_.l1_schedule->L1(gains_.l1, bulk_ratio);
  if (gains_.heavy_load) {
    const double gate = gains_.l1_schedule ? gains_.l1_schedule->Share(bulk_ratio) : 1.0;
    l2_ = gains_.heavy_load->L2(gains_.l2, mass_ratio, gate);
  }
}

template <typename S>
S BacksteppingController::Update(const SensorSample& sensor, const Reference& ref, bool adapt,
                                 ControllerState* state) {
  return Advance<S>(sensor, ref, adapt, state, nullptr);
}

template <typename S>
std::array<S, 2> BacksteppingController::UpdateWithRate(const SensorSample& sensor,
                                                        const Reference& ref, bool adapt,
                                                        ControllerState* state) {
  S rate = 0.0;
  const S p_l_desired = Advance<S>(sensor, ref, adapt, state, &rate);
  return {p_l_desired, rate};
}

template <typename S>
S BacksteppingController::Advance(const SensorSample& sensor, const Reference& ref, bool adapt,
                                  ControllerState* state, S* rate) {
  using std::fabs;
  const S x1 = sensor.y, x2 = sensor.v;
  const bool lugre = friction_ == Friction::kLuGre;
  OuterLoopEstimates& e = estimates_;
  const OuterLoopEstimates at_sample = e;
  last_y_ = sensor.y;
  first_ = false;

  const OuterLawTerms<S> law = EvaluateOuterLaw<S>(model_, l1_, l2_, lugre, x1, x2, ref, e);
  const S& r_g = law.r_g;
  const S& z2 = law.z2;
  const S& demand = law.demand;

  if (state) {
    state->z1 = ValueOf(law.z1);
    state->z2 = ValueOf(z2);
    state->theta_hat = e.theta;
    state->rho_hat = e.rho;
    state->beta0_hat = lugre ? e.beta0 : 0.0;
    state->beta1_hat = lugre ? e.beta1 : 0.0;
    state->zf0_hat = lugre ? e.zf0 : 0.0;
    state->zf1_hat = lugre ? e.zf1 : 0.0;
    state->p_l_desired = ValueOf(law.p_l_desired);
  }

  // Update laws (seed eqs. 15-20, and the bias's: regressor 1), all right-hand sides at t_k,
  // each estimate projected.
  const double T = period_;
  // At rest inside the hold's zone nothing integrates (rest_hold.h).
  const bool holding = hold_.Update(ValueOf(law.z1), ref.dy);
  adapt = adapt && !holding && fabs(x1) <= bounds_.adaptation_stroke;
  if (adapt) {
    e.theta[0] =
        bounds_.theta[0].Project(ValueOf(e.theta[0] + T * gains_.gamma_theta[0] * x1 * z2));
    e.theta[1] =
        bounds_.theta[1].Project(ValueOf(e.theta[1] + T * gains_.gamma_theta[1] * x2 * z2));
    e.rho = bounds_.rho.Project(ValueOf(e.rho - T * gains_.gamma_rho * demand * z2));
    if (fabs(law.z1) > bounds_.bias_dead_zone) {
      e.bias = bounds_.bias.Project(ValueOf(e.bias + T * gains_.gamma_bias * z2));
    }
  }
  // Near a still target the observers hold too: with x2 ~ 0 their relaxation r_g vanishes and
  // zf0 integrates -L1 z1 undamped, an integral action on a band the Stribeck drop makes hunt.
  if (lugre && !hold_.near()) {
    if (adapt) {
      e.beta0 = bounds_.beta0.Project(ValueOf(e.beta0 - T * gains_.gamma_beta0 * S(e.zf0) * z2));
      e.beta1 =
          bounds_.beta1.Project(ValueOf(e.beta1 + T * gains_.gamma_beta1 * S(e.zf1) * r_g * z2));
    }
    e.zf0 = ValueOf(ExactRelaxationStep<S>(e.zf0, r_g, x2 - z2, T));
    e.zf1 = ValueOf(ExactRelaxationStep<S>(e.zf1, r_g, x2 + r_g * z2, T));
  }

  if (rate && holding) {
    *rate = 0.0;
  } else if (rate) {
    // The estimates' rates are their slopes over the coming period: the update law's, or 0
    // where the adaptation pauses or the projection holds an estimate on its face.
    EstimateRates rates;
    if (adapt) {
      const auto slope = [T](double after, double before) {
        return ValueOf((S(after) - S(before)) / T);
      };
      rates.theta = {slope(e.theta[0], at_sample.theta[0]), slope(e.theta[1], at_sample.theta[1])};
      rates.rho = slope(e.rho, at_sample.rho);
      rates.bias = slope(e.bias, at_sample.bias);
      if (lugre) {
        rates.beta0 = slope(e.beta0, at_sample.beta0);
        rates.beta1 = slope(e.beta1, at_sample.beta1);
      }
    }
    // Along the reference: x1 = y_r, x2 = dy_r, dx2/dt = ddy_r (docs/control.md "casc-ff").
    const S y(ref.y), dy(ref.dy), ddy(ref.ddy);
    const OuterLawTerms<S> on_reference =
        EvaluateOuterLaw<S>(model_, l1_, l2_, lugre, y, dy, ref, at_sample);
    *rate = DesiredPressureRate<S>(model_, l1_, l2_, lugre, y, dy, ddy, ref, at_sample, rates,
                                   on_reference);
  }
  return law.p_l_desired;
}

template double BacksteppingController::Update(const SensorSample&, const Reference&, bool,
                                               ControllerState*);
template CountingScalar BacksteppingController::Update(const SensorSample&, const Reference&, bool,
                                                       ControllerState*);
template std::array<double, 2> BacksteppingController::UpdateWithRate(const SensorSample&,
                                                                      const Reference&, bool,
                                                                      ControllerState*);
template std::array<CountingScalar, 2> BacksteppingController::UpdateWithRate(const SensorSample&,
                                                                              const Reference&,
                                                                              bool,
                                                                              ControllerState*);

}  // namespace nhms
