// models/gantry.xml through nhms-sim --open-loop: two cylinders on two joints, a horizontal axis
// carrying a vertical one. The vertical axis balances its load against gravity at the pressure
// difference M g / A; each axis moves in the direction of its voltage while the other holds.

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/plant/plant.h"

#include "support/background_program.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms::test {
namespace {

constexpr double kRate = 200;      // rows per s
constexpr double kGravity = 9.81;  // m/s^2, MuJoCo's default

std::string GantryPath() { return std::string(NHMS_SOURCE_DIR) + "/models/gantry.xml"; }

// The output CSV by column name: one value per row.
std::map<std::string, std::vector<double>> ReadColumns(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::size_t i = 0;
    for (std::string field; std::getline(fields, field, ','); ++i) {
      columns[names.at(i)].push_back(std::stod(field));
    }
  }
  return columns;
}

class Gantry : public ::testing::Test {
 protected:
  void SetUp() override {
    // 0-0.6 s: both valves at 0 V, the head settles under gravity; 0.6-0.9 s: z up at 1.5 V,
    // 0.9-1.2 s: z down at -1.5 V, x held at 0 V; 1.2-2.2 s: both at rest (the head settles
    // again); 2.2-2.6 s: x forward at 2 V, z held; 2.6-3.0 s: x back at -2 V; then rest.
    const std::string in =
        dir_.Write("in.csv",
                   "t,x_axis,z_axis\n0,0,0\n0.6,0,1.5\n0.9,0,-1.5\n1.2,0,0\n2.2,2,0\n2.6,-2,0\n"
                   "3.0,0,0\n3.2,0,0\n");
    const ProgramResult run = RunToEnd(BinPath("nhms-sim"), {"--model", GantryPath(), "--open-loop",
                                                             in, "--output", dir_.Path("out.csv")});
    ASSERT_EQ(run.exit_code(), 0) << run.err;
    columns_ = ReadColumns(ReadFile(dir_.Path("out.csv")));
    const auto plant = Plant::FromFile(GantryPath());
    ASSERT_EQ(plant->cylinders(), 2);
    x_ = plant->parameters(0);
    z_ = plant->parameters(1);
  }

  // Column `name` at time t (s).
  double At(const std::string& name, double t) const {
    return columns_.at(name).at(static_cast<std::size_t>(std::lround(t * kRate)));
  }

  TempDir dir_;
  std::map<std::string, std::vector<double>> columns_;
  PlantParameters x_, z_;
};

TEST_F(Gantry, EachAxisHasItsOwnLoadAndNumerics) {
  EXPECT_EQ(x_.mass, 150.0);  // carriage and head
  EXPECT_EQ(z_.mass, 50.0);   // head
  EXPECT_EQ(x_.stroke, 0.25);
  EXPECT_EQ(z_.stroke, 0.1);
  EXPECT_EQ(x_.leakage, 2e-12);
  EXPECT_EQ(z_.leakage, 0.0);
  EXPECT_EQ(columns_.size(), 1u + 2 * 9);
  EXPECT_EQ(columns_.at("t").size(), static_cast<std::size_t>(3.2 * kRate) + 1);
}

// At rest the head's weight is carried by the pressure difference: A p_L - F_f = M g, and with
// |F_f| <= F_s the load pressure is within F_s / A of M g / A (about 5.2 bar).
TEST_F(Gantry, TheVerticalAxisBalancesItsLoadAtMgOverA) {
  const double weight = z_.mass * kGravity;
  for (double t : {0.6, 2.2}) {
    SCOPED_TRACE(t);
    const double p_l = At("z_axis/p_a", t) - At("z_axis/p_b", t);
    EXPECT_LT(std::abs(At("z_axis/v", t)), 1e-3);
    EXPECT_NEAR(z_.area * p_l - At("z_axis/f_friction", t), weight, 5e-3 * weight);
    EXPECT_NEAR(p_l, weight / z_.area, z_.f_static / z_.area);
  }
  // From p_A = p_B the head sank until the compressed oil carried it: A p_L = -k_h y, with the
  // oil's stiffness k_h = beta A^2 (1/V_A0 + 1/V_B0) (1.04e6 N/m: about half a millimetre).
  const double k_h = z_.bulk_modulus * z_.area * z_.area * (1 / z_.volume_a0 + 1 / z_.volume_b0);
  const double p_l = At("z_axis/p_a", 0.6) - At("z_axis/p_b", 0.6);
  EXPECT_NEAR(-k_h * At("z_axis/y", 0.6), z_.area * p_l, 0.02 * z_.area * p_l);
  // The horizontal axis feels no gravity: at rest and untouched until its valve opens.
  for (double t : {0.6, 1.2, 2.2}) {
    EXPECT_EQ(At("x_axis/y", t), 0.0);
    EXPECT_EQ(At("x_axis/p_a", t) - At("x_axis/p_b", t), 0.0);
  }
}

TEST_F(Gantry, EachAxisMovesWithItsVoltageWhileTheOtherHolds) {
  // z up on +1.5 V, down on -1.5 V; x untouched.
  EXPECT_GT(At("z_axis/y", 0.9) - At("z_axis/y", 0.6), 0.02);
  EXPECT_LT(At("z_axis/y", 1.2) - At("z_axis/y", 0.9), -0.02);
  EXPECT_EQ(At("x_axis/y", 0.9), 0.0);
  EXPECT_EQ(At("x_axis/y", 1.2), 0.0);
  // x forward on +2 V, back on -2 V; z holds its place within 0.1 mm.
  EXPECT_GT(At("x_axis/y", 2.6) - At("x_axis/y", 2.2), 0.03);
  EXPECT_LT(At("x_axis/y", 3.0) - At("x_axis/y", 2.6), -0.03);
  for (double t : {2.6, 3.0, 3.2}) {
    EXPECT_NEAR(At("z_axis/y", t), At("z_axis/y", 2.2), 1e-4) << "t = " << t;
  }
}

}  // namespace
}  // namespace nhms::test
