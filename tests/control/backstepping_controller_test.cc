#include "nhms/control/backstepping_controller.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "nhms/control/trajectory.h"

namespace nhms {
namespace {

constexpr double kPi = 3.14159265358979323846;

// docs/model.md defaults of the load and friction.
LoadModel Nominal() {
  LoadModel m;
  m.mass = 41;
  m.area = 946e-6;
  m.stiffness = 65000;
  m.damping = 500;
  m.sigma0 = 5880;
  m.sigma1 = 108;
  m.sigma2 = 500;
  m.f_coulomb = 100;
  m.f_static = 200;
  m.v_stribeck = 0.001;
  return m;
}

BacksteppingGains SeedGains() {
  BacksteppingGains g;
  g.l1 = g.l2 = 70;
  g.gamma_theta = {50, 50};
  g.gamma_beta0 = g.gamma_beta1 = 50;
  g.gamma_rho = 1e3;
  return g;
}

// The load of docs/model.md with the load pressure as its input (ideal inner loop):
// M dv/dt = -k y - d v + A p_L - F_f + F_load, LuGre F_f, a constant F_load (N),
// integrated by RK4 at 1/50 of a period.
class LoadWithLuGre {
 public:
  LoadWithLuGre(const LoadModel& m, double y0, double load_force)
      : m_(m), load_force_(load_force), x_{y0, 0, 0} {}

  void Advance(double p_l, double duration) {
    const int n = 50;
    const double h = duration / n;
    for (int i = 0; i < n; ++i) {
      const State k1 = Rate(x_, p_l), k2 = Rate(Add(x_, k1, h / 2), p_l),
                  k3 = Rate(Add(x_, k2, h / 2), p_l), k4 = Rate(Add(x_, k3, h), p_l);
      for (int j = 0; j < 3; ++j) x_[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
  }
  double y() const { return x_[0]; }
  double v() const { return x_[1]; }
  double z() const { return x_[2]; }

 private:
  using State = std::array<double, 3>;  // y, v, z
  static State Add(const State& a, const State& b, double h) {
    return {a[0] + h * b[0], a[1] + h * b[1], a[2] + h * b[2]};
  }
  State Rate(const State& x, double p_l) const {
    const double g =
        m_.f_coulomb + (m_.f_static - m_.f_coulomb) * std::exp(-std::fabs(x[1]) / m_.v_stribeck);
    const double dz = x[1] - m_.sigma0 * std::fabs(x[1]) * x[2] / g;
    const double friction = m_.sigma0 * x[2] + m_.sigma1 * dz + m_.sigma2 * x[1];
    const double dv =
        (-m_.stiffness * x[0] - m_.damping * x[1] + m_.area * p_l - friction + load_force_) /
        m_.mass;
    return {x[1], dv, dz};
  }
  LoadModel m_;
  double load_force_;
  State x_;
};

// Seed eq. (23) with the true parameters of `plant` and the estimates and errors at t_k:
// V = z1^2/2 + z2^2/2 + theta~' Gamma^-1 theta~ / 2 + b rho~^2 / (2 gamma)
//     + beta0 zf0~^2 / 2 + beta1 zf1~^2 / 2 + beta0~^2 / (2 gamma0) + beta1~^2 / (2 gamma1)
//     + bias~^2 / (2 gamma_b),
// x~ = x - x_hat; the bristle state z of the plant is what both zf observers estimate, the
// bias F_load / M. Without bias adaptation (gamma_b = 0) the bias term is left out: the
// estimate stays 0 and the plant has no load force.
double Lyapunov(const LoadModel& plant, const BacksteppingGains& g, const ControllerState& s,
                double z, double bias, double bias_hat) {
  const double theta1 = -plant.stiffness / plant.mass;
  const double theta2 = -(plant.damping + plant.sigma1 + plant.sigma2) / plant.mass;
  const double rho = plant.mass / plant.area, b = 1 / rho;
  const double beta0 = plant.sigma0 / plant.mass, beta1 = plant.sigma1 / plant.mass;
  auto sq = [](double x) { return x * x; };
  return sq(s.z1) / 2 + sq(s.z2) / 2 + sq(theta1 - s.theta_hat[0]) / (2 * g.gamma_theta[0]) +
         sq(theta2 - s.theta_hat[1]) / (2 * g.gamma_theta[1]) +
         b * sq(rho - s.rho_hat) / (2 * g.gamma_rho) + beta0 * sq(z - s.zf0_hat) / 2 +
         beta1 * sq(z - s.zf1_hat) / 2 + sq(beta0 - s.beta0_hat) / (2 * g.gamma_beta0) +
         sq(beta1 - s.beta1_hat) / (2 * g.gamma_beta1) +
         (g.gamma_bias > 0 ? sq(bias - bias_hat) / (2 * g.gamma_bias) : 0.0);
}

// The dissipation rate of seed eq. (24): -dV/dt = L1 z1^2 + L2 z2^2 + r_g (beta0 zf0~^2 +
// beta1 zf1~^2), with the plant's true g.
double Dissipation(const LoadModel& plant, const BacksteppingGains& g, const ControllerState& s,
                   double v, double z) {
  const double gv = (plant.f_coulomb + (plant.f_static - plant.f_coulomb) *
                                           std::exp(-std::fabs(v) / plant.v_stribeck)) /
                    plant.sigma0;
  const double r_g = std::fabs(v) / gv;
  auto sq = [](double x) { return x * x; };
  return g.l1 * sq(s.z1) + g.l2 * sq(s.z2) +
         r_g * (plant.sigma0 / plant.mass * sq(z - s.zf0_hat) +
                plant.sigma1 / plant.mass * sq(z - s.zf1_hat));
}

struct LyapunovRun {
  double dissipated = 0;  // int_0^t_end of the dissipation rate, rectangle rule
  double v0 = 0;          // V at t = 0
  double growth = 0;      // sum of the increases of V over all periods
  double max_rise = 0;    // largest single increase
  double v_end = 0;
  double z1_max_last = 0;  // max |z1| over the last second
  double z1_max = 0;
  // Where each estimate went: theta_hat[0], theta_hat[1], rho_hat, beta0_hat, beta1_hat, bias.
  std::array<double, 6> lowest, highest;
  double bias_end = 0;        // the bias estimate at the end, m/s^2
  long samples_on_bound = 0;  // samples with some estimate on a face of the law's box

  bool StayedIn(const EstimateBounds& b) const {
    const Interval box[] = {b.theta[0], b.theta[1], b.rho, b.beta0, b.beta1, b.bias};
    for (int i = 0; i < 6; ++i) {
      if (!box[i].Contains(lowest[i]) || !box[i].Contains(highest[i])) return false;
    }
    return true;
  }
};

struct Sine {
  double amplitude, frequency;  // m, Hz
};
constexpr Sine kGentle{0.002, 2.0};
constexpr Sine kPaperFast{0.005, 5.0};  // the paper's 5 Hz sine: |v| to 0.16 m/s

// 2 mm off at t = 0, then the filtered sine, for `duration` s, a constant `load_force` (N) on
// the load.
LyapunovRun Closed(const LoadModel& plant, const LoadModel& design, double period, Sine sine,
                   double duration = 4.0, const BacksteppingGains& gains = SeedGains(),
                   const EstimateBounds& bounds = {}, double load_force = 0) {
  BacksteppingController law(design, gains, bounds, BacksteppingController::Friction::kLuGre,
                             period);
  BesselTrajectory trajectory(150.0, period);
  LoadWithLuGre load(plant, 0.002, load_force);
  const double bias = load_force / plant.mass;
  LyapunovRun run;
  double last = 0, last_rate = 0;
  const long steps = std::lround(duration / period);
  for (long k = 0; k < steps; ++k) {
    const double t = k * period;
    SensorSample s;
    s.t = t;
    s.y = load.y();
    s.v = load.v();
    ControllerState state;
    const double bias_hat = law.estimates().bias;  // the one the law at t_k uses
    const double p_l = law.Update(s, trajectory.output(), true, &state);
    const double v = Lyapunov(plant, gains, state, load.z(), bias, bias_hat);
    const double rate = Dissipation(plant, gains, state, load.v(), load.z());
    if (k > 0) run.dissipated += period * (last_rate + rate) / 2;  // trapezoidal rule
    last_rate = rate;
    if (k == 0) run.v0 = v;
    if (k > 0 && v > last) {
      run.growth += v - last;
      run.max_rise = std::max(run.max_rise, v - last);
    }
    last = v;
    run.z1_max = std::max(run.z1_max, std::fabs(state.z1));
    const Interval box[] = {bounds.theta[0], bounds.theta[1], bounds.rho,
                            bounds.beta0,    bounds.beta1,    bounds.bias};
    const double estimate[] = {state.theta_hat[0], state.theta_hat[1], state.rho_hat,
                               state.beta0_hat,    state.beta1_hat,    bias_hat};
    bool on_bound = false;
    for (int i = 0; i < 6; ++i) {
      run.lowest[i] = k == 0 ? estimate[i] : std::min(run.lowest[i], estimate[i]);
      run.highest[i] = k == 0 ? estimate[i] : std::max(run.highest[i], estimate[i]);
      on_bound = on_bound || estimate[i] == box[i].lower || estimate[i] == box[i].upper;
    }
    run.samples_on_bound += on_bound;
    if (t >= duration - 1.0) run.z1_max_last = std::max(run.z1_max_last, std::fabs(state.z1));
    trajectory.Step(sine.amplitude * std::sin(2 * kPi * sine.frequency * t));
    load.Advance(p_l, period);
  }
  run.v_end = last;
  run.bias_end = law.estimates().bias;
  return run;
}

ModelErrorFactors Matched() { return {}; }

// The seed's estimate errors, except sigma_0: it also sits in g(x2), which the proof of
// eq. (24) takes as known; an error there is not covered by V.
ModelErrorFactors EstimateErrorsWithKnownG() { return {0.9, 1.1, 0.8, 0.8, 1.0, 1.2, 0.9}; }

TEST(BacksteppingController, LyapunovFunctionDoesNotGrowOnAMatchedPlant) {
  // Controller model = plant, ideal inner loop, the real period of 5 ms, 2 mm off at t = 0.
  const LyapunovRun run = Closed(Nominal(), Matched().Apply(Nominal()), 0.005, kGentle);
  // V(0) = z1^2/2 + z2^2/2 with z2 = L1 z1: (2e-3)^2 / 2 (1 + 70^2).
  EXPECT_NEAR(run.v0, 2e-6 * (1 + 70 * 70), 1e-12);
  // The hold of p_Ld over a period lets V rise a little between samples: in all 0.25 % of
  // V(0) here (it vanishes with T, next test). 1 % is the bound.
  EXPECT_LT(run.growth, 1e-2 * run.v0);
  EXPECT_LT(run.v_end, 1e-3 * run.v0);  // 2.4e-4 V(0)
  // z1 -> 0 on the smooth reference: from 2 mm to 20 um (1 %) in the last of 4 seconds.
  EXPECT_DOUBLE_EQ(run.z1_max, 0.002);
  EXPECT_LT(run.z1_max_last, 0.02 * 0.002);
}

TEST(BacksteppingController, WhatGrowthThereIsIsDiscretisationAndVanishesWithThePeriod) {
  // On the paper's fast sine, for four plants: matched and with the seed's estimate errors,
  // each with the nominal sigma_1 and with sigma_1 = 2000 N s/m, so that the zf1 / beta1
  // half of V weighs as much as the rest.
  LoadModel damped = Nominal();
  damped.sigma1 = 2000;
  for (const ModelErrorFactors& f : {Matched(), EstimateErrorsWithKnownG()}) {
    for (const LoadModel& plant : {Nominal(), damped}) {
      const LyapunovRun coarse = Closed(plant, f.Apply(plant), 0.005, kPaperFast);
      const LyapunovRun fine = Closed(plant, f.Apply(plant), 0.0005, kPaperFast);
      const std::string which =
          "mass factor " + std::to_string(f.mass) + ", sigma1 " + std::to_string(plant.sigma1);
      // Growth at T = 5 ms: 3e-4 .. 4e-3; at 0.5 ms: 0 .. 3e-5, a factor > 100 down.
      EXPECT_LE(fine.growth, coarse.growth / 20) << which;
      // The energy balance of eq. (24), V(t) - V(0) = -int (L1 z1^2 + L2 z2^2 + r_g (..)) dt,
      // holds to the first-order error of the sampled law: 0.4 .. 3.9 % at T = 0.5 ms (and
      // ten times less at 0.05 ms). A wrong sign in any update law breaks it by > 20 %.
      const double balance = fine.v_end - fine.v0 + fine.dissipated;
      EXPECT_LT(std::fabs(balance), 0.08 * fine.dissipated) << which;
      EXPECT_GT(fine.dissipated, 0.9 * 2e-6 * (1 + 70 * 70)) << which;  // at least V(0)'s z part
    }
  }
  const LyapunovRun coarse = Closed(Nominal(), Nominal(), 0.005, kPaperFast);
  const LyapunovRun fine = Closed(Nominal(), Nominal(), 0.0005, kPaperFast);
  EXPECT_LT(fine.z1_max_last, coarse.z1_max_last / 5);  // 7.0e-5 -> 7.6e-6 m
}

// The box between each prior and the true value, a little wider: the estimates start inside,
// the true parameters are inside, and fast adaptation overshoots onto the faces. The bias's
// prior is 0, its true value F_load / M.
EstimateBounds BoxAroundPriorAndTruth(const LoadModel& plant, const LoadModel& design,
                                      double load_force) {
  const BacksteppingEstimates truth = BacksteppingEstimates::Prior(plant);
  const BacksteppingEstimates prior = BacksteppingEstimates::Prior(design);
  const auto box = [](double a, double b) {
    const double lo = std::min(a, b), hi = std::max(a, b), margin = 0.02 * (hi - lo);
    return Interval{lo - margin, hi + margin};
  };
  EstimateBounds bounds;
  bounds.theta[0] = box(truth.theta[0], prior.theta[0]);
  bounds.theta[1] = box(truth.theta[1], prior.theta[1]);
  bounds.rho = box(truth.rho, prior.rho);
  bounds.beta0 = box(truth.beta0, prior.beta0);
  bounds.beta1 = box(truth.beta1, prior.beta1);
  bounds.bias = box(load_force / plant.mass, 0.0);
  return bounds;
}

TEST(BacksteppingController, ProjectionKeepsTheEstimatesInTheirBoxAndVStillFalls) {
  // The design model with the seed's errors, adapting 100x faster than the seed so that the
  // estimates reach the faces; at 0.5 ms the sampled law is close to the continuous one. A
  // constant load force of 100 N (F_s / 2) gives the bias estimate a true value to find.
  const LoadModel plant = Nominal(), design = EstimateErrorsWithKnownG().Apply(plant);
  BacksteppingGains fast = SeedGains();
  fast.gamma_theta = {5e7, 5e4};
  fast.gamma_rho = 1e6;
  fast.gamma_beta0 = fast.gamma_beta1 = 5e3;
  fast.gamma_bias = 1e4;
  const double load_force = 100;
  const EstimateBounds bounds = BoxAroundPriorAndTruth(plant, design, load_force);
  const LyapunovRun free = Closed(plant, design, 0.0005, kPaperFast, 4.0, fast, {}, load_force);
  const LyapunovRun boxed =
      Closed(plant, design, 0.0005, kPaperFast, 4.0, fast, bounds, load_force);
  ASSERT_FALSE(free.StayedIn(bounds));  // unprojected, some estimate leaves the box
  EXPECT_TRUE(boxed.StayedIn(bounds));
  EXPECT_GT(boxed.samples_on_bound, 100);  // the projection acted
  // The bias among them: unprojected it leaves its box, projected it reaches a face.
  const Interval& bias_box = bounds.bias;
  EXPECT_FALSE(bias_box.Contains(free.lowest[5]) && bias_box.Contains(free.highest[5]));
  EXPECT_TRUE(boxed.lowest[5] == bias_box.lower || boxed.highest[5] == bias_box.upper);
  // V' <= -(L1 z1^2 + L2 z2^2 + ...) still holds: V(t) - V(0) + dissipated <= the sampled
  // law's first-order error (as in the unprojected test, 8 % of what was dissipated).
  EXPECT_LT(boxed.v_end - boxed.v0 + boxed.dissipated, 0.08 * boxed.dissipated);
  EXPECT_LT(boxed.growth, 0.01 * boxed.v0 + free.growth);
  EXPECT_LT(boxed.z1_max_last, 2 * free.z1_max_last + 1e-6);
}

TEST(BacksteppingController, TheBiasLearnsAConstantLoadForceAndVStillFalls) {
  // A constant 150 N on the load (3/4 of F_s), the matched model, 0.5 ms, the gentle sine:
  // without the bias the load runs up to 0.24 mm off in the last second; with it 2 um, the
  // estimate finds F_load / M (to 0.7 %), and V(t) - V(0) + dissipated stays within the
  // sampled law's error (V includes the bias term).
  const LoadModel plant = Nominal();
  const double load_force = 150, truth = load_force / plant.mass;
  BacksteppingGains with_bias = SeedGains();
  with_bias.gamma_bias = 1e3;
  const LyapunovRun without =
      Closed(plant, plant, 0.0005, kGentle, 4.0, SeedGains(), {}, load_force);
  const LyapunovRun with = Closed(plant, plant, 0.0005, kGentle, 4.0, with_bias, {}, load_force);
  EXPECT_NEAR(with.bias_end, truth, 0.01 * truth);
  EXPECT_EQ(without.bias_end, 0.0);
  EXPECT_LT(with.z1_max_last, without.z1_max_last / 10);
  EXPECT_LT(std::fabs(with.v_end - with.v0 + with.dissipated), 0.08 * with.dissipated);
}

TEST(BacksteppingController, AdaptationHoldsWhilePausedAndNearTheEndStop) {
  const LoadModel m = Nominal();
  EstimateBounds bounds;
  bounds.adaptation_stroke = 0.048;
  BacksteppingController law(m, SeedGains(), bounds, BacksteppingController::Friction::kLuGre,
                             0.005);
  const BacksteppingEstimates prior = BacksteppingEstimates::Prior(m);
  SensorSample s;
  s.y = 0.01;
  s.v = 0.05;
  Reference r;
  ControllerState state;
  law.Update(s, r, false, &state);  // paused: the valve saturated
  law.Update(s, r, false, &state);
  EXPECT_EQ(state.rho_hat, prior.rho);
  EXPECT_EQ(state.theta_hat, prior.theta);
  EXPECT_NE(state.zf0_hat, 0.0);  // the bristle observers still run
  s.y = 0.049;                    // inside the end-stop margin
  law.Update(s, r, true, &state);
  law.Update(s, r, true, &state);
  EXPECT_EQ(state.rho_hat, prior.rho);
  EXPECT_EQ(state.beta0_hat, prior.beta0);
  s.y = 0.01;
  law.Update(s, r, true, &state);
  law.Update(s, r, true, &state);
  EXPECT_NE(state.rho_hat, prior.rho);
}

TEST(BacksteppingController, TheBiasHoldsInsideItsDeadZone) {
  const LoadModel m = Nominal();
  BacksteppingGains g = SeedGains();
  g.gamma_bias = 100;
  EstimateBounds bounds;
  bounds.bias_dead_zone = 6e-5;
  BacksteppingController law(m, g, bounds, BacksteppingController::Friction::kViscousOnly, 0.005);
  SensorSample s;
  s.y = 5e-5;  // at rest, |z1| = 50 um: inside
  const Reference r;
  ControllerState state;
  law.Update(s, r, true, &state);
  EXPECT_EQ(law.estimates().bias, 0.0);
  EXPECT_NE(law.estimates().theta, BacksteppingEstimates::Prior(m).theta);  // the others adapt
  s.y = -7e-5;  // outside: the bias moves along z2 = L1 z1 < 0
  law.Update(s, r, true, &state);
  EXPECT_DOUBLE_EQ(law.estimates().bias, 0.005 * 100 * 70 * -7e-5);
}

TEST(BacksteppingController, InitialEstimatesComeFromTheDesignModel) {
  const LoadModel d = ModelErrorFactors{0.9, 1.1, 0.8, 0.8, 0.8, 1.2, 0.9}.Apply(Nominal());
  BacksteppingController law(d, SeedGains(), EstimateBounds{},
                             BacksteppingController::Friction::kLuGre, 0.005);
  ControllerState s;
  law.Update(SensorSample{}, Reference{}, true, &s);
  EXPECT_DOUBLE_EQ(s.theta_hat[0], -0.8 * 65000 / (0.9 * 41));
  EXPECT_DOUBLE_EQ(s.theta_hat[1], -(0.8 * 500 + 1.2 * 108 + 0.9 * 500) / (0.9 * 41));
  EXPECT_DOUBLE_EQ(s.rho_hat, 0.9 * 41 / (1.1 * 946e-6));
  EXPECT_DOUBLE_EQ(s.beta0_hat, 0.8 * 5880 / (0.9 * 41));
  EXPECT_DOUBLE_EQ(s.beta1_hat, 1.2 * 108 / (0.9 * 41));
  EXPECT_EQ(s.zf0_hat, 0.0);
  EXPECT_EQ(s.zf1_hat, 0.0);
  EXPECT_EQ(s.p_l_desired, 0.0);  // at rest on a zero reference
}

// The sample both hand checks below use: y 2 mm, v 20 mm/s against y_r 1 mm, dy_r 10 mm/s,
// ddy_r 0.5 m/s^2.
std::pair<SensorSample, Reference> HandSample() {
  SensorSample s;
  s.y = 0.002;
  s.v = 0.02;
  Reference r;
  r.y = 0.001;
  r.dy = 0.01;
  r.ddy = 0.5;
  return {s, r};
}

TEST(BacksteppingController, DesiredPressureFollowsTheStabilisingFunction) {
  // One sample by hand, zf_hat = 0 so both variants agree:
  // z1 = 1e-3, z2 = 0.02 - 0.01 + 70e-3 = 0.08, dalpha1 = -70 (0.02 - 0.01) = -0.7,
  // alpha2 = -z1 - 70 z2 - (theta1 y + theta2 v) - 0.7, p_Ld = rho (alpha2 + ddy_r).
  const LoadModel m = Nominal();
  const auto [s, r] = HandSample();
  const double theta1 = -m.stiffness / m.mass;
  const double theta2 = -(m.damping + m.sigma1 + m.sigma2) / m.mass;
  const double alpha2 = -1e-3 - 70 * 0.08 - (theta1 * 0.002 + theta2 * 0.02) - 0.7;
  const double expected = m.mass / m.area * (alpha2 + 0.5);
  for (auto friction :
       {BacksteppingController::Friction::kLuGre, BacksteppingController::Friction::kViscousOnly}) {
    BacksteppingController law(m, SeedGains(), EstimateBounds{}, friction, 0.005);
    ControllerState state;
    const double p_l_desired = law.Update(s, r, true, &state);
    EXPECT_NEAR(p_l_desired, expected, 1e-9 * std::fabs(expected));
    EXPECT_EQ(state.p_l_desired, p_l_desired);
    EXPECT_NEAR(state.z1, 1e-3, 1e-15);
    EXPECT_NEAR(state.z2, 0.08, 1e-15);
  }
}

// L1 scheduled on the estimated beta ratio: the same sample as above, whose z1 = 1e-3 and
// x2 - dy_r = 0.01 make z2 = 0.01 + L1 1e-3 and dalpha1 = -0.01 L1; l1_low 30 below theta_b
// 0.6, the design's 70 from 0.9, linear between (50 at 0.75); no schedule: 70 at any theta_b.
TEST(BacksteppingController, ThePositionGainFollowsItsScheduleOnTheEstimatedBeta) {
  const LoadModel m = Nominal();
  const auto [s, r] = HandSample();
  const auto expected_at = [&](double l1) {
    const double theta1 = -m.stiffness / m.mass;
    const double theta2 = -(m.damping + m.sigma1 + m.sigma2) / m.mass;
    const double z2 = 0.01 + l1 * 1e-3;
    const double alpha2 = -1e-3 - 70 * z2 - (theta1 * 0.002 + theta2 * 0.02) - 0.01 * l1;
    return m.mass / m.area * (alpha2 + 0.5);
  };
  BacksteppingGains gains = SeedGains();
  gains.l1_schedule = PositionGainSchedule{30, 0.6, 0.9};
  for (const auto& [bulk_ratio, l1] :
       {std::pair{0.3, 30.0}, {0.6, 30.0}, {0.75, 50.0}, {0.9, 70.0}, {1.5, 70.0}}) {
    BacksteppingController law(m, gains, EstimateBounds{},
                               BacksteppingController::Friction::kViscousOnly, 0.005);
    law.ScheduleOn(bulk_ratio);
    ControllerState state;
    const double p_l_desired = law.Update(s, r, true, &state);
    const double expected = expected_at(l1);
    EXPECT_NEAR(p_l_desired, expected, 1e-9 * std::fabs(expected)) << "theta_b " << bulk_ratio;
    EXPECT_NEAR(state.z2, 0.01 + l1 * 1e-3, 1e-15) << "theta_b " << bulk_ratio;
  }
  BacksteppingController fixed(m, SeedGains(), EstimateBounds{},
                               BacksteppingController::Friction::kViscousOnly, 0.005);
  fixed.ScheduleOn(0.3);
  ControllerState state;
  EXPECT_NEAR(fixed.Update(s, r, true, &state), expected_at(70), 1e-9 * std::fabs(expected_at(70)));
}

TEST(BacksteppingController, CascWithoutFrictionCompensationKeepsNoFrictionEstimates) {
  const LoadModel m = Nominal();
  BacksteppingController lugre(m, SeedGains(), EstimateBounds{},
                               BacksteppingController::Friction::kLuGre, 0.005);
  BacksteppingController viscous(m, SeedGains(), EstimateBounds{},
                                 BacksteppingController::Friction::kViscousOnly, 0.005);
  SensorSample s;
  s.y = 0.001;
  s.v = 0.05;
  Reference r;
  ControllerState a, b;
  for (int k = 0; k < 20; ++k) {
    lugre.Update(s, r, true, &a);
    viscous.Update(s, r, true, &b);
  }
  EXPECT_NE(a.zf0_hat, 0.0);
  EXPECT_NE(a.zf1_hat, 0.0);
  EXPECT_EQ(b.zf0_hat, 0.0);
  EXPECT_EQ(b.zf1_hat, 0.0);
  EXPECT_EQ(b.beta0_hat, 0.0);
  EXPECT_EQ(b.beta1_hat, 0.0);
  // theta adapts on phi z2 alone, the same in both; rho sees the friction terms through p_Ld.
  EXPECT_EQ(a.theta_hat, b.theta_hat);
  EXPECT_NE(a.rho_hat, b.rho_hat);
  EXPECT_NE(a.p_l_desired, b.p_l_desired);
}

TEST(BacksteppingController, BristleObserversUseTheExactStepAndStayStableWhenFast) {
  // At 10 m/s the relaxation rate r_g = |v| / g is ~470 1/s: r_g T = 2.35, where explicit
  // Euler would oscillate and diverge. The exact step goes straight to the fixed point
  // zf0 = (x2 - z2) / r_g, zf1 = (x2 + r_g z2) / r_g of the held inputs.
  const LoadModel m = Nominal();
  BacksteppingGains g = SeedGains();
  g.gamma_theta = {0, 0};
  g.gamma_rho = g.gamma_beta0 = g.gamma_beta1 = 0;
  BacksteppingController law(m, g, EstimateBounds{}, BacksteppingController::Friction::kLuGre,
                             0.005);
  SensorSample s;
  s.v = 10.0;
  Reference r;
  r.dy = 10.0;  // z2 = x2 - dy_r + L1 z1 = 0 at y = y_r
  ControllerState state;
  for (int k = 0; k < 50; ++k) law.Update(s, r, true, &state);
  const double gv =
      (m.f_coulomb + (m.f_static - m.f_coulomb) * std::exp(-10.0 / m.v_stribeck)) / m.sigma0;
  const double r_g = 10.0 / gv;
  ASSERT_GT(r_g * 0.005, 2.0);
  EXPECT_NEAR(state.zf0_hat, 10.0 / r_g, 1e-12);
  EXPECT_NEAR(state.zf1_hat, 10.0 / r_g, 1e-12);
  // From zero, monotonically: after one step zf = (1 - exp(-r_g T)) x2 / r_g.
  law.Reset();
  law.Update(s, r, true, &state);
  law.Update(s, r, true, &state);
  EXPECT_NEAR(state.zf0_hat, -std::expm1(-r_g * 0.005) * 10.0 / r_g, 1e-12);
}

}  // namespace
}  // namespace nhms
