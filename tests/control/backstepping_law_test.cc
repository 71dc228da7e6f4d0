// casc-ff's dp_Ld/dt (control/backstepping_law.h) against a central difference of p_Ld along a
// smooth motion: every argument of the law moves (load, reference, estimates, observers), and
// the difference must converge to the analytic derivative as its step shrinks, at O(h^2).

#include "nhms/control/backstepping_law.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace nhms {
namespace {

// The design model of docs/control.md: nominal x the seed's model-error factors.
LoadModel DesignModel() {
  LoadModel m;
  m.mass = 0.9 * 41;
  m.area = 1.1 * 946e-6;
  m.stiffness = 0.8 * 65000;
  m.damping = 0.8 * 500;
  m.sigma0 = 0.8 * 5880;
  m.sigma1 = 1.2 * 108;
  m.sigma2 = 0.9 * 500;
  m.f_coulomb = 100;
  m.f_static = 200;
  m.v_stribeck = 0.001;
  return m;
}

constexpr double kL1 = 100, kL2 = 70;

// A motion with x2 > 0 throughout (|x2| has a kink at 0), slow enough near 2 mm/s that the
// Stribeck term matters: x1 = c t + b sin(w t), with the reference a sum of sines.
struct Motion {
  double c, b, w;
  double x1(double t) const { return c * t + b * std::sin(w * t); }
  double x2(double t) const { return c + b * w * std::cos(w * t); }
  double a(double t) const { return -b * w * w * std::sin(w * t); }
};

Reference ReferenceAt(double t) {
  const double r = 0.004, w = 9;
  Reference ref;
  ref.y = 0.001 + r * std::sin(w * t);
  ref.dy = r * w * std::cos(w * t);
  ref.ddy = -r * w * w * std::sin(w * t);
  ref.higher[0] = -r * w * w * w * std::cos(w * t);
  return ref;
}

// The adapted estimates drift linearly at constant rates.
const EstimateRates kRates{{-300, -4}, 2000, 20, 0.5, 3};

OuterLoopEstimates AdaptedAt(double t) {
  OuterLoopEstimates e;
  e.theta = {-1409 + kRates.theta[0] * t, -26.5 + kRates.theta[1] * t};
  e.rho = 35460 + kRates.rho * t;
  e.beta0 = 127.5 + kRates.beta0 * t;
  e.beta1 = 3.51 + kRates.beta1 * t;
  e.bias = 1.2 + kRates.bias * t;
  return e;
}

// The observers (seed eqs. 19, 20) integrated along the motion by RK4, from zf = (1, 2) mm at
// t = 0, in steps of at most 1e-4 s that end exactly at t.
std::array<double, 2> ObserversAt(const LoadModel& m, const Motion& motion, double t) {
  const auto rate = [&](double s, const std::array<double, 2>& zf) {
    const OuterLawTerms<double> law = EvaluateOuterLaw<double>(
        m, kL1, kL2, true, motion.x1(s), motion.x2(s), ReferenceAt(s), AdaptedAt(s));
    const double x2 = motion.x2(s);
    return std::array<double, 2>{x2 - law.r_g * zf[0] - law.z2,
                                 x2 - law.r_g * zf[1] + law.r_g * law.z2};
  };
  std::array<double, 2> zf{1e-3, 2e-3};
  const int n = std::max(1, static_cast<int>(std::ceil(t / 1e-4)));
  const double h = t / n;
  for (int i = 0; i < n; ++i) {
    const double s = i * h;
    const auto add = [](const std::array<double, 2>& x, const std::array<double, 2>& k, double f) {
      return std::array<double, 2>{x[0] + f * k[0], x[1] + f * k[1]};
    };
    const auto k1 = rate(s, zf), k2 = rate(s + h / 2, add(zf, k1, h / 2)),
               k3 = rate(s + h / 2, add(zf, k2, h / 2)), k4 = rate(s + h, add(zf, k3, h));
    for (int j = 0; j < 2; ++j) zf[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return zf;
}

OuterLoopEstimates EstimatesAt(const LoadModel& m, const Motion& motion, bool lugre, double t) {
  OuterLoopEstimates e = AdaptedAt(t);
  if (lugre) {
    const std::array<double, 2> zf = ObserversAt(m, motion, t);
    e.zf0 = zf[0];
    e.zf1 = zf[1];
  }
  return e;
}

double DesiredPressureAt(const LoadModel& m, const Motion& motion, bool lugre, double t) {
  return EvaluateOuterLaw<double>(m, kL1, kL2, lugre, motion.x1(t), motion.x2(t), ReferenceAt(t),
                                  EstimatesAt(m, motion, lugre, t))
      .p_l_desired;
}

double AnalyticRate(const LoadModel& m, const Motion& motion, bool lugre, double t) {
  const OuterLoopEstimates e = EstimatesAt(m, motion, lugre, t);
  const Reference ref = ReferenceAt(t);
  const OuterLawTerms<double> law =
      EvaluateOuterLaw<double>(m, kL1, kL2, lugre, motion.x1(t), motion.x2(t), ref, e);
  return DesiredPressureRate<double>(m, kL1, kL2, lugre, motion.x1(t), motion.x2(t), motion.a(t),
                                     ref, e, kRates, law);
}

// |central difference - analytic| at steps h, h/10, h/100, at five instants of two motions.
void ExpectSecondOrderConvergence(bool lugre) {
  const LoadModel m = DesignModel();
  const Motion motions[] = {{0.02, 0.002, 7}, {0.005, 0.0005, 7}};
  for (const Motion& motion : motions) {
    for (const double t : {0.05, 0.2, 0.37, 0.5, 0.81}) {
      const double analytic = AnalyticRate(m, motion, lugre, t);
      ASSERT_GT(std::fabs(analytic), 1e4) << "t " << t;  // Pa/s: a derivative worth checking
      std::vector<double> errors;
      for (const double h : {1e-2, 1e-3, 1e-4}) {
        const double difference = (DesiredPressureAt(m, motion, lugre, t + h) -
                                   DesiredPressureAt(m, motion, lugre, t - h)) /
                                  (2 * h);
        errors.push_back(std::fabs(difference - analytic));
      }
      const std::string where = "t " + std::to_string(t) + " s, x2 " +
                                std::to_string(motion.x2(t)) + " m/s, dp_Ld/dt " +
                                std::to_string(analytic) + " Pa/s";
      // O(h^2): each tenth of the step takes the error down about 100x (50x allowed).
      EXPECT_LT(errors[1], errors[0] / 50) << where;
      EXPECT_LT(errors[2], errors[1] / 50) << where;
      EXPECT_LT(errors[2], 1e-5 * std::fabs(analytic)) << where;
    }
  }
}

TEST(DesiredPressureRate, ConvergesToTheCentralDifferenceOfPLdWithLuGre) {
  ExpectSecondOrderConvergence(true);
}

TEST(DesiredPressureRate, ConvergesToTheCentralDifferenceOfPLdViscousOnly) {
  ExpectSecondOrderConvergence(false);
}

}  // namespace
}  // namespace nhms
