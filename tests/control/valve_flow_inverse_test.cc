// casc-ff's valve inverse (control/valve_flow_inverse.h, docs/control.md "casc-ff") against the
// forward model it inverts, written out here: a critically centred valve at opening x = u / u_max
// passes Q = K_v x sqrt((p_S - s p_L) / 2), s = sign(Q), and the load needs
// Q = A v + (V0 / (2 beta)) dp_L/dt + C_l p_L.
#include "nhms/control/valve_flow_inverse.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "nhms/control/op_count.h"

#include "control/pressure_design_model.h"

namespace nhms {
namespace {

using test::NominalHydraulics;

// The load flow the chambers need (m^3/s).
double LoadFlow(const HydraulicDesign& h, double velocity, double p_l_rate, double p_l) {
  return h.area * velocity + h.volume / (2 * h.bulk_modulus) * p_l_rate + h.leakage * p_l;
}

// The forward valve: the flow (m^3/s) of voltage u (V) at load pressure p_l (Pa).
double ValveFlow(const HydraulicDesign& h, double u, double p_l) {
  const double drop = u >= 0 ? h.supply_pressure - p_l : h.supply_pressure + p_l;
  return h.flow_gain * (u / h.u_max) * std::sqrt(drop / 2);
}

TEST(ValveFlowInverse, GivesTheVoltageWhoseFlowIsTheLoadFlow) {
  const HydraulicDesign h = NominalHydraulics();
  const ValveFlowInverse inverse(h);
  int checked = 0;
  for (double v : {-0.2, -0.03, 0.0, 1e-4, 0.05, 0.3}) {
    for (double rate : {-4e8, -1e6, 0.0, 2e7}) {
      // Up to 90 % of p_S either way: the drop across the lands stays above the 1 % floor.
      for (double p_l : {-90e5, -30e5, 0.0, 12e5, 90e5}) {
        const double flow = LoadFlow(h, v, rate, p_l);
        const double u = inverse.Voltage<double>(v, rate, p_l);
        EXPECT_NEAR(ValveFlow(h, u, p_l), flow, 1e-12 * std::fabs(flow))
            << "v " << v << " dp_L/dt " << rate << " p_L " << p_l;
        // The voltage has the flow's sign: flow into A opens the valve towards A.
        EXPECT_EQ(u > 0, flow > 0);
        EXPECT_EQ(u < 0, flow < 0);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 120);
}

// Numbers at one point, worked by hand: A v = 946e-6 * 0.1 = 9.46e-5 m^3/s at p_L = 0 passes
// K_v x sqrt(p_S / 2) = 3.56e-7 x sqrt(5e6) = 7.960e-4 x, so x = 0.11884, u = 1.1884 V.
TEST(ValveFlowInverse, AtZeroLoadPressureItIsTheVelocityFeedforward) {
  const HydraulicDesign h = NominalHydraulics();
  const ValveFlowInverse inverse(h);
  const double u = inverse.Voltage<double>(0.1, 0.0, 0.0);
  EXPECT_NEAR(u, 10 * 9.46e-5 / (3.56e-7 * std::sqrt(5e6)), 1e-12);
  EXPECT_NEAR(u, 1.1884, 1e-4);
  // Linear in the flow at a fixed p_L: twice the velocity, twice the voltage; the opposite one,
  // the opposite voltage (the drop is p_S either way at p_L = 0).
  EXPECT_NEAR(inverse.Voltage<double>(0.2, 0.0, 0.0), 2 * u, 1e-12);
  EXPECT_EQ(inverse.Voltage<double>(-0.1, 0.0, 0.0), -u);
}

// The drop across the lands depends on the flow's direction: into A it is p_S - p_L, out of it
// p_S + p_L. At p_L = 50 bar the same flow needs sqrt(3) times the voltage into A that it needs
// out of A (drops 50 and 150 bar).
TEST(ValveFlowInverse, TheDropFollowsTheSignOfTheFlow) {
  const HydraulicDesign h = NominalHydraulics();
  const ValveFlowInverse inverse(h);
  const double p_l = 50e5;
  const double into_a = inverse.Voltage<double>(0.05, 0.0, p_l);
  const double out_of_a = inverse.Voltage<double>(-0.05, 0.0, p_l);
  ASSERT_GT(into_a, 0);
  ASSERT_LT(out_of_a, 0);
  // The leakage C_l p_L adds 1e-5 m^3/s to both: compare on the flows themselves.
  const double flow_in = LoadFlow(h, 0.05, 0.0, p_l), flow_out = LoadFlow(h, -0.05, 0.0, p_l);
  EXPECT_NEAR((into_a / flow_in) / (out_of_a / flow_out), std::sqrt(3.0), 1e-12);
  // Where the flow changes sign the voltage passes through zero, not through a jump of the
  // drop's root.
  const double v_zero = -h.leakage * p_l / h.area;  // A v + C_l p_L = 0
  EXPECT_NEAR(inverse.Voltage<double>(v_zero, 0.0, p_l), 0.0, 1e-12);
  EXPECT_GT(inverse.Voltage<double>(v_zero + 1e-9, 0.0, p_l), 0.0);
  EXPECT_LT(inverse.Voltage<double>(v_zero - 1e-9, 0.0, p_l), 0.0);
}

// Near |p_L| = p_S the flow per volt goes to zero: below 1 % of p_S across the lands the inverse
// holds the flow per volt of a 1 bar drop, so the voltage stays finite (not clamped: the PID's
// clamp bounds the sum) and the same beyond p_S.
TEST(ValveFlowInverse, HoldsTheFlowPerVoltBelowOnePercentOfSupplyAcrossTheLands) {
  const HydraulicDesign h = NominalHydraulics();
  const ValveFlowInverse inverse(h);
  const double v = 0.01;
  const double floor_drop = 0.01 * h.supply_pressure;
  const auto at_floor = [&](double p_l) {
    return h.u_max * LoadFlow(h, v, 0.0, p_l) / (h.flow_gain * std::sqrt(floor_drop / 2));
  };
  for (double p_l : {99e5, 99.9e5, 100e5, 120e5}) {
    const double u = inverse.Voltage<double>(v, 0.0, p_l);
    EXPECT_TRUE(std::isfinite(u)) << p_l;
    EXPECT_NEAR(u, at_floor(p_l), 1e-12 * at_floor(p_l)) << p_l;
  }
  // Just above the floor it is the valve's own root again.
  const double p_l = 98e5;
  EXPECT_NEAR(ValveFlow(h, inverse.Voltage<double>(v, 0.0, p_l), p_l), LoadFlow(h, v, 0.0, p_l),
              1e-12 * LoadFlow(h, v, 0.0, p_l));
  // The mirror: flow out of A against p_L near -p_S.
  EXPECT_NEAR(inverse.Voltage<double>(-v, 0.0, -100e5), -at_floor(100e5), 1e-12 * at_floor(100e5));
}

// docs/control.md "casc-ff": the overlap is not inverted (the PID's integral carries it), so the
// voltage is the critically centred valve's whatever the overlap.
TEST(ValveFlowInverse, DoesNotInvertTheOverlap) {
  HydraulicDesign wide = NominalHydraulics();
  wide.overlap = 0.2;
  HydraulicDesign none = NominalHydraulics();
  none.overlap = 0;
  for (double v : {-0.05, 0.002, 0.1}) {
    EXPECT_EQ(ValveFlowInverse(wide).Voltage<double>(v, 1e6, 20e5),
              ValveFlowInverse(none).Voltage<double>(v, 1e6, 20e5));
  }
}

// The operation counter (control/op_count.h) runs the same arithmetic: the same voltage.
TEST(ValveFlowInverse, CountingScalarGivesTheSameVoltage) {
  const ValveFlowInverse inverse(NominalHydraulics());
  const double u = inverse.Voltage<double>(0.07, -3e7, -25e5);
  const CountingScalar counted = inverse.Voltage<CountingScalar>(
      CountingScalar(0.07), CountingScalar(-3e7), CountingScalar(-25e5));
  EXPECT_EQ(ValueOf(counted), u);
}

}  // namespace
}  // namespace nhms
