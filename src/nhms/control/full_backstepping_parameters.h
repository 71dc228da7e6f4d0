#pragma once
// The constants of bs2's law (docs/bs2.md) and what one evaluation of it returns. The law itself
// is generated: control/full_backstepping_law.h.

namespace nhms {

// Design model of docs/bs2.md, starred where the seed gives a model error, and the gains.
struct FullBacksteppingParameters {
  double l1 = 0, l2 = 0, l3 = 0, l4 = 0, l5 = 0;  // error-system gains, 1/s
  double a = 0;                                   // (d* + sigma_2*) / M*, 1/s
  double b = 0;                                   // A* / M*, m^2/kg
  double h = 0;                                   // 2 beta / V0, Pa/m^3
  double area = 0;                                // A*, m^2
  double c_l = 0;                                 // internal leakage, m^3/(s Pa)
  double k_v = 0;    // valve flow gain, m^3/(s sqrt(Pa)) at full opening
  double p_s = 0;    // supply pressure, Pa
  double omega = 0;  // spool natural frequency, rad/s
  double zeta = 0;   // spool damping ratio
  double eps = 0;    // width of the smooth sign tanh(x_v / eps) in the flow, normalised spool
  double gamma = 0;  // adaptation gain of theta = k/M, 1/(m^2 s^2)
  // Lyapunov weights V = sum c_i z_i^2 / 2 (c1 = c2 = 1); the law cancels the cross terms
  // for any c > 0. With lambda (1/s): c3 = (b / lambda)^2, c4 = c3 (h / lambda)^2,
  // c5 = c4 (k_v sqrt(p_s / 2) / lambda)^2 (lambda = 1: the usual weights).
  double c3 = 0, c4 = 0, c5 = 0;
  double u_max = 0;  // V
};

// One evaluation of the law at t_k.
template <typename S>
struct FullBacksteppingTerms {
  S u;           // V, before the clamp to +-u_max
  S z[5];        // errors: m, m/s, Pa, m^3/s (flow), 1/s (spool rate)
  S theta_rate;  // d theta_hat / dt = gamma tau_5, 1/s^3
  S alpha[4];    // stabilising functions: dy_r - L1 z1, p_Ld, Q_d, desired spool rate
};

// For the tests of the derivation: D(alpha_k) along the model with theta_hat held, and
// d alpha_k / d theta_hat.
template <typename S>
struct FullBacksteppingDerivativeTerms {
  S d_alpha[4];
  S dtheta_alpha[4];
};

}  // namespace nhms
