// Servo valve and chambers inside the MuJoCo step: the orifice's laminar region, the pressure
// build-up of a blocked piston, the flow balance of a free load, and the mirror symmetry.

#include "nhms/plant/hydraulic_actuator.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "nhms/plant/plant.h"

#include "plant_test_support.h"
#include "support/model_text.h"
#include "support/temp_dir.h"

namespace nhms::test {
namespace {

using test::DefaultModelText;
using test::Replace;
using test::TempDir;

constexpr double kPi = 3.14159265358979323846;

std::string DefaultModelPath() { return std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml"; }

// The orifice's root r(dp) = dp / (dp^2 + p_tr^2)^(1/4) as docs/model.md "Orifice flow, with a
// laminar region" writes it: the expected flows below are computed from it, independently of
// the plugin's OrificeRoot.
double ModelOrificeRoot(const PlantParameters& p, double dp) {
  return dp / std::pow(dp * dp + p.transition_pressure * p.transition_pressure, 0.25);
}

int ActivationOf(const mjModel* m, const char* actuator) {
  return mj_name2id(m, mjOBJ_ACTUATOR, actuator) - (m->nu - m->na);
}

// r(dp) = dp / (dp^2 + p_tr^2)^(1/4) is smooth through dp = 0: finite, odd, with the laminar
// slope 1/sqrt(p_tr) there, and sqrt(dp) (turbulent) far from it.
TEST(HydraulicActuator, OrificeIsSmoothThroughZeroPressureDrop) {
  const double p_tr = 1e5;
  EXPECT_EQ(OrificeRoot(0.0, p_tr), 0.0);
  EXPECT_EQ(OrificeRoot(-0.0, p_tr), 0.0);
  for (double dp : {1e-300, 1e-12, 1.0, 1e3, 1e5, 1e7}) {
    EXPECT_TRUE(std::isfinite(OrificeRoot(dp, p_tr)));
    EXPECT_EQ(OrificeRoot(-dp, p_tr), -OrificeRoot(dp, p_tr));
  }
  const double slope_at_zero = 1 / std::sqrt(p_tr);
  for (double h : {1.0, 1e-3}) {
    const double central = (OrificeRoot(h, p_tr) - OrificeRoot(-h, p_tr)) / (2 * h);
    EXPECT_NEAR(central, slope_at_zero, 1e-9 * slope_at_zero) << "h = " << h;
  }
  // Turbulent: (1 + (p_tr/dp)^2)^(-1/4) = 1 - 2.5e-5 at dp = 100 p_tr.
  EXPECT_NEAR(OrificeRoot(1e7, p_tr) / std::sqrt(1e7), 1 - 2.5e-5, 1e-8);
  // The slope is continuous: no kink where the laminar region meets the turbulent one.
  double previous_slope = slope_at_zero;
  for (double dp = 1e3; dp < 1e7; dp *= 1.01) {
    const double slope = (OrificeRoot(dp * 1.000001, p_tr) - OrificeRoot(dp, p_tr)) / (dp * 1e-6);
    EXPECT_LT(std::abs(slope - previous_slope), 0.03 * slope_at_zero) << "dp = " << dp;
    previous_slope = slope;
  }
}

// A blocked piston (v = 0) with the spool held open: at the first instant
// dp_A/dt = beta / V_A Q_A with Q_A from the orifice equation, and the same for B, here written
// out from docs/model.md independently of the plugin. MuJoCo computes act_dot through the registry.
TEST(HydraulicActuator, BlockedPistonPressureRateFollowsTheOrificeFlow) {
  const auto plant = Plant::FromFile(DefaultModelPath());
  const PlantParameters& p = plant->parameters();
  const mjModel* m = plant->model();
  mjData* d = mj_makeData(m);
  for (double x_v : {0.5, -0.3, 1.4}) {
    mj_resetData(m, d);
    const double p_a = 3e6, p_b = 6e6, y = 0.01;
    d->qpos[0] = y;
    d->act[ActivationOf(m, "spool_position")] = x_v;
    d->act[ActivationOf(m, "pressure_a")] = p_a;
    d->act[ActivationOf(m, "pressure_b")] = p_b;
    d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "spool_position")] = x_v * p.u_max;
    mj_forward(m, d);

    const double x_c = std::min(std::max(x_v, -1.0), 1.0);
    const double x_e = (x_c > 0 ? 1 : -1) * std::max(std::abs(x_c) - p.overlap, 0.0);
    const double x_plus = std::max(x_e, 0.0), x_minus = std::max(-x_e, 0.0);
    const double q_a = p.flow_gain * (x_plus * ModelOrificeRoot(p, p.supply_pressure - p_a) -
                                      x_minus * ModelOrificeRoot(p, p_a - p.tank_pressure));
    const double q_b = p.flow_gain * (x_minus * ModelOrificeRoot(p, p.supply_pressure - p_b) -
                                      x_plus * ModelOrificeRoot(p, p_b - p.tank_pressure));
    const double q_l = p.leakage * (p_a - p_b);
    const double dp_a = p.bulk_modulus / (p.volume_a0 + p.area * y) * (q_a - q_l);
    const double dp_b = p.bulk_modulus / (p.volume_b0 - p.area * y) * (q_b + q_l);
    EXPECT_NEAR(d->act_dot[ActivationOf(m, "pressure_a")], dp_a, 1e-12 * std::abs(dp_a))
        << "x_v = " << x_v;
    EXPECT_NEAR(d->act_dot[ActivationOf(m, "pressure_b")], dp_b, 1e-12 * std::abs(dp_b))
        << "x_v = " << x_v;
    // The spool sits where its voltage puts it: no acceleration (x_v = 1.4 is past the stroke,
    // the saturated voltage pulls it back).
    const double u_s = std::min(x_v, 1.0);
    EXPECT_NEAR(d->act_dot[ActivationOf(m, "spool_rate")],
                p.spool_omega * p.spool_omega * (u_s - x_v), 1e-9);
    // At rest with z = 0 the friction is 0: the passive force is the spring's and A p_L.
    EXPECT_NEAR(d->qfrc_passive[0], -p.stiffness * y + p.area * (p_a - p_b), 1e-9);
  }
  mj_deleteData(d);
}

// Blocked over time (a huge mass): the integrated pressure follows the same rate at first, then
// chamber A fills towards supply and B drains towards tank, smoothly, until only the leakage flows:
// C_l p_L = K_v x+ r(p_S - p_A) = K_v x+ r(p_B - p_T). That leaves both pressure drops inside the
// laminar region (< p_tr), where a pure square-root orifice would have an infinite slope.
TEST(HydraulicActuator, BlockedPistonFillsToSupplySmoothly) {
  const TempDir dir;
  const auto plant =
      PlantFromText(dir, Replace(DefaultModelText(), "mass=\"41\"", "mass=\"1e15\""));
  const PlantParameters& p = plant->parameters();
  PlantState s = plant->Truth();
  s.x_v = 0.5;
  plant->SetState(s);
  const double u = 0.5 * p.u_max;  // holds the spool at x_v = 0.5
  const double h = plant->timestep();
  const double x_plus = 0.5 - p.overlap;
  const double p0 = 0.5 * p.supply_pressure;
  const double rate = p.bulk_modulus / p.volume_a0 * p.flow_gain * x_plus * ModelOrificeRoot(p, p0);
  plant->AdvanceVoltage(u, h);
  // The rate falls as chamber A fills: over one 0.25 ms step the mean is 0.3 % below the first.
  EXPECT_NEAR((plant->Truth().p_a - p0) / h, rate, 5e-3 * rate);

  double previous = plant->Truth().p_a;
  for (int k = 0; k < 400; ++k) {
    plant->AdvanceVoltage(u, 0.005);
    const PlantState now = plant->Truth();
    ASSERT_TRUE(std::isfinite(now.p_a) && std::isfinite(now.p_b));
    EXPECT_GE(now.p_a, previous - 1e-6) << "chamber A fills monotonically";
    EXPECT_LT(now.p_a, p.supply_pressure);
    previous = now.p_a;
  }
  const PlantState end = plant->Truth();
  EXPECT_NEAR(std::abs(end.v), 0.0, 1e-9);
  const double leak = p.leakage * (end.p_a - end.p_b);
  EXPECT_NEAR(p.flow_gain * x_plus * ModelOrificeRoot(p, p.supply_pressure - end.p_a), leak,
              1e-6 * leak);
  EXPECT_NEAR(p.flow_gain * x_plus * ModelOrificeRoot(p, end.p_b - p.tank_pressure), leak,
              1e-6 * leak);
  EXPECT_NEAR(p.supply_pressure - end.p_a, end.p_b - p.tank_pressure, 1e-6 * p.supply_pressure);
  EXPECT_GT(p.supply_pressure - end.p_a, 0.0);
  EXPECT_LT(p.supply_pressure - end.p_a, p.transition_pressure);
}

// Valve held open, load free (no spring, long stroke): the load settles at the velocity where
// flow and force balance. With dp_A/dt = dp_B/dt = 0 and x+ = x_e > 0, x- = 0:
//   K_v x_e r(p_S - p_A) = A v + C_l p_L = K_v x_e r(p_B - p_T)
// so (r is one-to-one) p_S - p_A = p_B - p_T, i.e. p_A = (p_S + p_T + p_L)/2,
// p_B = (p_S + p_T - p_L)/2; with dz/dt = 0 the load balance is A p_L = (d + sigma_2) v + G(v).
// Hence v is the root of  K_v x_e r((p_S - p_T - p_L(v))/2) - A v - C_l p_L(v) = 0,
// p_L(v) = ((d + sigma_2) v + G(v)) / A, which decreases strictly in v: found by bisection.
TEST(HydraulicActuator, OpenValveFreeLoadSettlesAtTheFlowBalanceVelocity) {
  const TempDir dir;
  std::string text = Replace(DefaultModelText(), "stiffness=\"65000\"", "stiffness=\"0\"");
  text = Replace(text, "range=\"-0.05 0.05\"", "range=\"-1 1\"");
  const auto plant = PlantFromText(dir, text);
  const PlantParameters& p = plant->parameters();
  const double u = 2.0;  // V: x_v -> 0.2, x_e = 0.18

  const double x_e = u / p.u_max - p.overlap;
  const auto load_pressure = [&](double v) {
    const double g = p.f_coulomb + (p.f_static - p.f_coulomb) * std::exp(-v / p.v_stribeck);
    return ((p.damping + p.sigma2) * v + g) / p.area;
  };
  const auto balance = [&](double v) {
    const double p_l = load_pressure(v);
    return p.flow_gain * x_e *
               ModelOrificeRoot(p, 0.5 * (p.supply_pressure - p.tank_pressure - p_l)) -
           p.area * v - p.leakage * p_l;
  };
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) (balance(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double v_expected = 0.5 * (lo + hi);
  const double p_l = load_pressure(v_expected);
  EXPECT_NEAR(v_expected, 0.1485, 0.0005);  // about 0.15 m/s at 2 V, as docs/model.md implies

  plant->AdvanceVoltage(u, 2.0);
  const PlantState s = plant->Truth();
  EXPECT_NEAR(s.v, v_expected, 1e-6 * v_expected);
  EXPECT_NEAR(s.p_a, 0.5 * (p.supply_pressure + p.tank_pressure + p_l), 1e-6 * p.supply_pressure);
  EXPECT_NEAR(s.p_b, 0.5 * (p.supply_pressure + p.tank_pressure - p_l), 1e-6 * p.supply_pressure);
  EXPECT_LT(s.y, 0.5) << "still inside the stroke";
}

// u -> -u mirrors everything: y, v, z, x_v, w_v change sign and the chambers swap (the cylinder
// is symmetric: V_A0 = V_B0, p_T = 0 and the initial p_A = p_B). A sine drives the spool through
// the overlap and the load through v = 0, so every branch of the equations is exercised.
TEST(HydraulicActuator, OppositeVoltageMirrorsTheResponse) {
  const auto plus = Plant::FromFile(DefaultModelPath());
  const auto minus = Plant::FromFile(DefaultModelPath());
  const auto voltage = [](double t) { return 3.0 * std::sin(2 * kPi * 5 * t) + 0.5; };
  const auto a = RunOpenLoop(*plus, 0.005, 120, voltage);
  const auto b = RunOpenLoop(*minus, 0.005, 120, [&](double t) { return -voltage(t); });
  double largest_y = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(b[k].y, -a[k].y, 1e-15) << "k = " << k;
    EXPECT_NEAR(b[k].v, -a[k].v, 1e-13) << "k = " << k;
    EXPECT_NEAR(b[k].z, -a[k].z, 1e-15) << "k = " << k;
    EXPECT_NEAR(b[k].x_v, -a[k].x_v, 1e-13) << "k = " << k;
    EXPECT_NEAR(b[k].w_v, -a[k].w_v, 1e-10) << "k = " << k;
    EXPECT_NEAR(b[k].p_a, a[k].p_b, 1e-7) << "k = " << k;
    EXPECT_NEAR(b[k].p_b, a[k].p_a, 1e-7) << "k = " << k;
    EXPECT_NEAR(b[k].f_friction, -a[k].f_friction, 1e-9) << "k = " << k;
    largest_y = std::max(largest_y, std::abs(a[k].y));
  }
  EXPECT_GT(largest_y, 1e-3) << "the load must actually move";
}

// An ideal inner loop delivers the load pressure exactly: the sensors read it, the load feels
// A p_L, and over a long hold the load settles where the spring balances that force (minus the
// bristle's share of the friction, which a constant force cannot move past breakaway).
TEST(HydraulicActuator, IdealInnerLoopHoldsTheLoadPressureExactly) {
  const auto plant = Plant::FromFile(DefaultModelPath());
  const PlantParameters& p = plant->parameters();
  const double p_l = 20e5;  // Pa: 1893 N, far beyond breakaway (F_s = 200 N)
  for (int k = 0; k < 400; ++k) plant->AdvanceLoadPressure(p_l, 0.005);
  const SensorSample s = plant->Sense();
  const PlantState x = plant->Truth();
  EXPECT_DOUBLE_EQ(s.load_pressure(), p_l);
  EXPECT_DOUBLE_EQ(s.p_a + s.p_b, p.supply_pressure);  // about the initial mean
  EXPECT_DOUBLE_EQ(x.f_hydraulic, p.area * p_l);
  // At rest: k y = A p_L - F_f, with |F_f| at most the breakaway force.
  EXPECT_NEAR(x.v, 0.0, 1e-6);
  EXPECT_NEAR(p.stiffness * x.y, p.area * p_l - x.f_friction, 1e-3 * p.area * p_l);
  EXPECT_LE(std::fabs(x.f_friction), p.f_static);
}

}  // namespace
}  // namespace nhms::test
