#include "nhms/analysis/pressure_plant_linearisation.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "nhms/plant/hydraulic_actuator.h"

namespace nhms::test {
namespace {

std::string ModelPath() { return std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml"; }

TEST(PressurePlantLinearisation, JacobianOfThePlantsRatesMatchesTheirDerivatives) {
  // Load moving at 0.2 m/s against 7 bar, the spool open P->A: the central differences of
  // HydraulicActuator::Evaluate against the derivatives of the equations of docs/model.md.
  const auto plant = Plant::FromFile(ModelPath());
  const PlantParameters& p = plant->parameters();
  const PressureOperatingPoint op = TrimPressureLoop(p, "test", 0.004, 0.2, 7e5);
  ASSERT_TRUE(op.steady);
  ASSERT_GT(op.x_v, p.overlap);
  const LinearPressurePlant linear = LinearisePressurePlant(*plant, op);
  EXPECT_LT(linear.relative_error, 1e-6);

  const double v_a = p.volume_a0 + p.area * op.y, v_b = p.volume_b0 - p.area * op.y;
  const double opening = op.x_v - p.overlap;
  // d r(dp) / d dp for r = dp (dp^2 + p_tr^2)^(-1/4).
  const auto root_slope = [&](double dp) {
    const double s = dp * dp + p.transition_pressure * p.transition_pressure;
    return std::pow(s, -0.25) - 0.5 * dp * dp * std::pow(s, -1.25);
  };
  const double drop_a = p.supply_pressure - op.p_a, drop_b = op.p_b - p.tank_pressure;
  const double w = p.spool_omega;
  const double tol = 1e-6;
  EXPECT_NEAR(linear.a(1, 0), -w * w, tol * w * w);
  EXPECT_NEAR(linear.a(1, 1), -2 * p.spool_zeta * w, tol * w);
  EXPECT_NEAR(linear.b(1), w * w / p.u_max, tol * w * w);
  const double flow_gain_a =
      p.bulk_modulus / v_a * p.flow_gain * OrificeRoot(drop_a, p.transition_pressure);
  const double flow_gain_b =
      -p.bulk_modulus / v_b * p.flow_gain * OrificeRoot(drop_b, p.transition_pressure);
  EXPECT_NEAR(linear.a(2, 0), flow_gain_a, tol * std::abs(flow_gain_a));
  EXPECT_NEAR(linear.a(3, 0), flow_gain_b, tol * std::abs(flow_gain_b));
  const double a_pa =
      -p.bulk_modulus / v_a * (p.flow_gain * opening * root_slope(drop_a) + p.leakage);
  const double b_pb =
      -p.bulk_modulus / v_b * (p.flow_gain * opening * root_slope(drop_b) + p.leakage);
  EXPECT_NEAR(linear.a(2, 2), a_pa, tol * std::abs(a_pa));
  EXPECT_NEAR(linear.a(3, 3), b_pb, tol * std::abs(b_pb));
  EXPECT_NEAR(linear.a(2, 3), p.bulk_modulus / v_a * p.leakage,
              1e-4 * p.bulk_modulus / v_a * p.leakage);
}

TEST(PressurePlantLinearisation, TrimmedPointKeepsTheChambersSteady) {
  const auto plant = Plant::FromFile(ModelPath());
  const PlantParameters& p = plant->parameters();
  const HydraulicEquations equations(p);
  for (const double v : {-0.3, 0.1, 0.25}) {
    const PressureOperatingPoint op = TrimPressureLoop(p, "test", 0.003, v, -4e5);
    EXPECT_NEAR(op.p_a - op.p_b, -4e5, 1e-6);
    // Rates of order beta / V A v = 1.6e8 Pa/s for 0.3 m/s: steady means far below that.
    EXPECT_LT(std::abs(equations.PressureRateA(op.y, op.v, op.x_v, op.p_a, op.p_b)), 1e-2);
    EXPECT_LT(std::abs(equations.PressureRateB(op.y, op.v, op.x_v, op.p_a, op.p_b)), 1e-2);
  }
}

}  // namespace
}  // namespace nhms::test
