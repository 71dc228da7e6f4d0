// LuGre friction (seed eqs. 1-3) inside the MuJoCo step: steady sliding and the bristle at rest.

#include <cmath>
#include <cstdio>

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
using test::WithNumeric;

// G(v) written out from docs/model.md, independent of the plugin's code.
double StribeckForce(const PlantParameters& p, double v) {
  return p.f_coulomb + (p.f_static - p.f_coulomb) * std::exp(-std::abs(v) / p.v_stribeck);
}

// The load on a frictional slide and nothing else: a huge mass holds the velocity, no spring or
// damper, the hydraulic force held at 0 (ideal inner loop), a stroke long enough to slide far.
std::string SlidingModel(double timestep) {
  std::string text = DefaultModelText();
  text = Replace(text, "mass=\"41\"", "mass=\"1e15\"");
  text = Replace(text, "stiffness=\"65000\"", "stiffness=\"0\"");
  text = Replace(text, "damping=\"500\"", "damping=\"0\"");
  text = Replace(text, "range=\"-0.05 0.05\"", "range=\"-10 10\"");
  text = WithNumeric(text, "volume_a0", "1");
  text = WithNumeric(text, "volume_b0", "1");
  char step[64];
  std::snprintf(step, sizeof step, "timestep=\"%.17g\"", timestep);
  return Replace(text, "timestep=\"2.5e-4\"", step);
}

class LuGreSteadySliding : public ::testing::TestWithParam<double> {};

// At constant v the bristle settles at z = G(v)/sigma_0 sign(v) over a sliding distance of a few
// G/sigma_0 (17-34 mm here), and the friction at G(v) sign(v) + sigma_2 v: the Stribeck curve.
TEST_P(LuGreSteadySliding, BristleAndForceReachTheStribeckCurve) {
  const double v0 = GetParam();
  const double distance = 0.5;  // m: e^(-distance sigma_0 / G) < 1e-7 of the start left
  const double duration = distance / std::abs(v0);
  const int steps = 10000;
  const TempDir dir;
  const auto plant = PlantFromText(dir, SlidingModel(duration / steps));
  const PlantParameters& p = plant->parameters();

  PlantState start;
  start.v = v0;
  start.p_a = start.p_b = 0.5 * p.supply_pressure;
  plant->SetState(start);
  plant->AdvanceLoadPressure(0.0, steps * plant->timestep());

  const PlantState end = plant->Truth();
  ASSERT_NEAR(end.v, v0, 1e-4 * std::abs(v0)) << "the huge mass must hold the velocity";
  const double g = StribeckForce(p, end.v);
  const double sign = v0 > 0 ? 1.0 : -1.0;
  EXPECT_NEAR(end.z, sign * g / p.sigma0, 1e-6 * g / p.sigma0);
  EXPECT_NEAR(end.f_friction, sign * g + p.sigma2 * end.v, 1e-6 * g);
  EXPECT_NEAR(end.y, v0 * duration, 1e-5 * distance) << "the load must have slid the distance";
}

// v_s = 1 mm/s: speeds below, near and above it, both directions.
INSTANTIATE_TEST_SUITE_P(Speeds, LuGreSteadySliding,
                         ::testing::Values(2e-4, -2e-4, 1e-3, -1e-3, 5e-3, -5e-3, 5e-2, -5e-2));

// The Stribeck dip: sliding slowly costs more force (near F_s) than sliding fast (near F_c),
// once the viscous part sigma_2 v is taken off.
TEST(LuGreFriction, SlowSlidingNeedsMoreForceThanFastSliding) {
  const auto steady_force = [](double v) {
    const TempDir dir;
    const double duration = 0.5 / v;
    const auto plant = PlantFromText(dir, SlidingModel(duration / 10000));
    PlantState start;
    start.v = v;
    start.p_a = start.p_b = 0.5 * plant->parameters().supply_pressure;
    plant->SetState(start);
    plant->AdvanceLoadPressure(0.0, 10000 * plant->timestep());
    return plant->Truth().f_friction - plant->parameters().sigma2 * plant->Truth().v;
  };
  const double slow = steady_force(1e-4), fast = steady_force(1e-1);
  EXPECT_NEAR(slow, 190.5, 0.1);   // F_c + (F_s - F_c) e^-0.1
  EXPECT_NEAR(fast, 100.0, 1e-6);  // F_c
}

// At rest the bristle is a spring: F_f = sigma_0 z (dz/dt = v - sigma_0 |v| z / G = 0 at v = 0).
TEST(LuGreFriction, AtRestTheBristleIsASpring) {
  const auto plant = Plant::FromFile(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml");
  const double sigma0 = plant->parameters().sigma0;
  for (double z : {-3e-3, -1e-5, 0.0, 2e-6, 1e-2}) {
    PlantState s = plant->Truth();
    s.v = 0;
    s.z = z;
    plant->SetState(s);
    EXPECT_DOUBLE_EQ(plant->Truth().f_friction, sigma0 * z) << "z = " << z;
  }
}

// A force below breakaway, held on a free load, comes to rest on the bristle alone: at
// equilibrium v = 0 and sigma_0 z = F. (The seed's sigma_0 is soft, F/sigma_0 = 10 mm; the load
// creeps towards rest, as LuGre does under a constant force, at a few nm/s after 4 s.)
TEST(LuGreFriction, ASubBreakawayForceIsHeldByTheBristleSpring) {
  const TempDir dir;
  const auto plant =
      PlantFromText(dir, Replace(DefaultModelText(), "stiffness=\"65000\"", "stiffness=\"0\""));
  const PlantParameters& p = plant->parameters();
  const double force = 60;  // N < F_c = 100 N
  plant->AdvanceLoadPressure(force / p.area, 4.0);
  const PlantState s = plant->Truth();
  EXPECT_GT(s.v, 0.0);
  EXPECT_LT(s.v, 1e-8);
  EXPECT_NEAR(p.sigma0 * s.z, force, 1e-6 * force);
  EXPECT_NEAR(s.f_friction, force, 1e-6 * force);
}

}  // namespace
}  // namespace nhms::test
