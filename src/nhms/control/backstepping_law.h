#pragma once
// The outer loop's control law as pure functions of the state (docs/control.md "Outer loop"):
// p_Ld from the measurement, the reference and the estimates, and for casc-ff its time
// derivative dp_Ld/dt, one more backstepping step (docs/control.md "casc-ff").
// BacksteppingController runs them; the tests check the derivative against p_Ld along a
// trajectory. On the scalar S: double, or CountingScalar for the cost count.

#include <array>
#include <cmath>

#include "nhms/control/load_model.h"
#include "nhms/control/trajectory.h"

namespace nhms {

// The estimates of the outer loop at one sample.
struct OuterLoopEstimates {
  std::array<double, 2> theta{};  // [-k/M (1/s^2), -(d + sigma_1 + sigma_2)/M (1/s)]
  double rho = 0;                 // M/A, kg/m^2
  double beta0 = 0, beta1 = 0;    // sigma_0/M (1/s^2), sigma_1/M (1/s)
  double zf0 = 0, zf1 = 0;        // filtered bristle estimates, m
  double bias = 0;                // F_bias/M, m/s^2: a constant force (friction's mean, offsets)
};

// d/dt of the adapted estimates (the observers' rates follow from their own ODE).
struct EstimateRates {
  std::array<double, 2> theta{};  // 1/s^3, 1/s^2
  double rho = 0;                 // kg/(m^2 s)
  double beta0 = 0, beta1 = 0;    // 1/s^3, 1/s^2
  double bias = 0;                // m/s^3
};

// The law's intermediate terms at one sample: what the update laws and the derivative reuse.
template <typename S>
struct OuterLawTerms {
  S stribeck;     // exp(-|x2| / v_s)
  S g;            // G(x2) / sigma_0, m (the seed's g)
  S r_g;          // |x2| / g, 1/s: the bristle relaxation rate
  S z1, z2;       // position and velocity errors, m, m/s
  S demand;       // alpha2 + ddy_r, the desired acceleration, m/s^2
  S p_l_desired;  // rho_hat demand, Pa
};

// The law (seed eq. 13, reconstructed, with a bias): z1 = x1 - y_r, z2 = x2 - dy_r + L1 z1,
// alpha2 = -z1 - L2 z2 - phi' theta - bias - L1 (x2 - dy_r) [+ beta0 zf0 - r_g beta1 zf1],
// p_Ld = rho (alpha2 + ddy_r). `lugre` false drops the bracket (casc).
template <typename S>
OuterLawTerms<S> EvaluateOuterLaw(const LoadModel& model, double l1, double l2, bool lugre,
                                  const S& x1, const S& x2, const Reference& ref,
                                  const OuterLoopEstimates& e) {
  using std::exp;
  using std::fabs;
  OuterLawTerms<S> t;
  t.stribeck = exp(-fabs(x2) / model.v_stribeck);
  t.g = (model.f_coulomb + (model.f_static - model.f_coulomb) * t.stribeck) / model.sigma0;
  t.r_g = fabs(x2) / t.g;

  t.z1 = x1 - ref.y;
  const S alpha1 = -l1 * t.z1;
  t.z2 = x2 - ref.dy - alpha1;
  const S dalpha1 = -l1 * (x2 - ref.dy);
  S alpha2 = -t.z1 - l2 * t.z2 - (x1 * e.theta[0] + x2 * e.theta[1] + e.bias) + dalpha1;
  if (lugre) alpha2 += e.beta0 * S(e.zf0) - t.r_g * e.beta1 * e.zf1;
  t.demand = alpha2 + ref.ddy;
  t.p_l_desired = e.rho * t.demand;
  return t;
}

// dp_Ld/dt along a motion (x1, x2, dx2/dt = acceleration), by the chain rule through every
// argument of EvaluateOuterLaw: the reference's derivatives come from the Bessel filter
// (ref.higher[0] is d3y_r/dt3), the adapted estimates move at `rates`, the observers by their
// ODE (seed eqs. 19, 20). `t` is EvaluateOuterLaw at the same arguments. casc-ff takes it along
// the reference (x1 = y_r, x2 = dy_r, acceleration = ddy_r).
template <typename S>
S DesiredPressureRate(const LoadModel& model, double l1, double l2, bool lugre, const S& x1,
                      const S& x2, const S& acceleration, const Reference& ref,
                      const OuterLoopEstimates& e, const EstimateRates& rates,
                      const OuterLawTerms<S>& t) {
  using std::fabs;
  const S& a = acceleration;
  const S dz1 = x2 - ref.dy;
  const S dz2 = a - ref.ddy + l1 * dz1;
  const S ddalpha1 = -l1 * (a - ref.ddy);
  const S dregression =
      x2 * e.theta[0] + a * e.theta[1] + x1 * rates.theta[0] + x2 * rates.theta[1] + rates.bias;
  S dalpha2 = -dz1 - l2 * dz2 - dregression + ddalpha1;
  if (lugre) {
    // r_g = |x2| / g(x2): d r_g / d x2 = sign(x2) (1 + |x2| (F_s - F_c) exp(-|x2|/v_s) /
    // (sigma_0 v_s g)) / g.
    const double sign = x2 > 0.0 ? 1.0 : (x2 < 0.0 ? -1.0 : 0.0);
    const double slope = (model.f_static - model.f_coulomb) / (model.sigma0 * model.v_stribeck);
    const S dr_g = sign * (1.0 + fabs(x2) * slope * t.stribeck / t.g) / t.g * a;
    const S dzf0 = x2 - t.r_g * e.zf0 - t.z2;
    const S dzf1 = x2 - t.r_g * e.zf1 + t.r_g * t.z2;
    dalpha2 += rates.beta0 * S(e.zf0) + e.beta0 * dzf0 -
               (dr_g * e.beta1 * e.zf1 + t.r_g * rates.beta1 * e.zf1 + t.r_g * e.beta1 * dzf1);
  }
  return rates.rho * t.demand + e.rho * (dalpha2 + ref.higher[0]);
}

}  // namespace nhms
