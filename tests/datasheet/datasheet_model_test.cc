// nhms-model: the seed's datasheet gives models/nhms.xml's plant value for value and step for step;
// figures are converted from their units and commented; a missing, unit-less or wrongly-unitted
// figure exits 2 naming its line; several cylinders are named as models with several are.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "nhms/datasheet/datasheet.h"
#include "nhms/datasheet/mjcf_writer.h"
#include "nhms/plant/plant.h"

#include "support/background_program.h"
#include "support/one_line_error.h"
#include "support/temp_dir.h"

namespace nhms {
namespace {

const std::string kSeed = std::string(NHMS_SOURCE_DIR) + "/config/datasheets/seed.yaml";
const std::string kShipped = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";

std::string SeedText() {
  std::ifstream in(kSeed);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The seed's sheet with one line replaced (or removed, replacement empty).
std::string SeedWith(const std::string& line_pattern, const std::string& replacement) {
  return std::regex_replace(SeedText(), std::regex(line_pattern), replacement);
}

// Line number (1-based) of the first line of `text` containing `fragment`.
int LineOf(const std::string& text, const std::string& fragment) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(fragment) != std::string::npos) return n;
  }
  return -1;
}

TEST(DatasheetModelTest, TheSeedsSheetIsTheShippedPlantValueForValueAndStepForStep) {
  test::TempDir dir;
  const std::string made = dir.Write("seed.xml", WriteMjcf(ReadDatasheet(kSeed)));
  const auto a = Plant::FromFile(made);
  const auto b = Plant::FromFile(kShipped);
  const PlantParameters& p = a->parameters();
  const PlantParameters& q = b->parameters();
  // Every parameter exactly: the same doubles, so the same run.
  EXPECT_EQ(p.mass, q.mass);
  EXPECT_EQ(p.stiffness, q.stiffness);
  EXPECT_EQ(p.damping, q.damping);
  EXPECT_EQ(p.stroke, q.stroke);
  EXPECT_EQ(p.area, q.area);
  EXPECT_EQ(p.volume_a0, q.volume_a0);
  EXPECT_EQ(p.volume_b0, q.volume_b0);
  EXPECT_EQ(p.bulk_modulus, q.bulk_modulus);
  EXPECT_EQ(p.leakage, q.leakage);
  EXPECT_EQ(p.u_max, q.u_max);
  EXPECT_EQ(p.spool_omega, q.spool_omega);
  EXPECT_EQ(p.spool_zeta, q.spool_zeta);
  EXPECT_EQ(p.overlap, q.overlap);
  EXPECT_EQ(p.flow_gain, q.flow_gain);
  EXPECT_EQ(p.supply_pressure, q.supply_pressure);
  EXPECT_EQ(p.tank_pressure, q.tank_pressure);
  EXPECT_EQ(p.transition_pressure, q.transition_pressure);
  EXPECT_EQ(p.sigma0, q.sigma0);
  EXPECT_EQ(p.sigma1, q.sigma1);
  EXPECT_EQ(p.sigma2, q.sigma2);
  EXPECT_EQ(p.f_coulomb, q.f_coulomb);
  EXPECT_EQ(p.f_static, q.f_static);
  EXPECT_EQ(p.v_stribeck, q.v_stribeck);
  EXPECT_EQ(a->timestep(), b->timestep());
  EXPECT_EQ(a->model()->opt.integrator, b->model()->opt.integrator);
  EXPECT_EQ(a->model()->jnt_solref[0], b->model()->jnt_solref[0]);
  // And MuJoCo steps them alike: 0.5 s of a voltage that drives the load into its end stop.
  a->Reset();
  b->Reset();
  double y_max = 0;
  for (int k = 0; k < 100; ++k) {
    const double u = k < 50 ? 6.0 : -3.0;
    a->AdvanceVoltage(u, 0.005);
    b->AdvanceVoltage(u, 0.005);
    const PlantState s = a->Truth(), t = b->Truth();
    ASSERT_EQ(s.y, t.y) << "at t = " << s.t;
    ASSERT_EQ(s.p_a, t.p_a) << "at t = " << s.t;
    ASSERT_EQ(s.p_b, t.p_b) << "at t = " << s.t;
    y_max = std::max(y_max, s.y);
  }
  EXPECT_GT(y_max, 0.04);  // the run went somewhere: over 40 mm of the 50 to the end stop
}

TEST(DatasheetModelTest, FiguresAreConvertedFromTheirUnitsAndEachValueSaysItsFigure) {
  test::TempDir dir;
  const std::string sheet = dir.Write("rig.yaml", R"(model: rig
cylinder:
  rod: double
  bore: 50 mm
  rod_diameter: 28 mm
  stroke: 200 mm
  dead_volume_a: 50 cm^3
  dead_volume_b: 60 cm^3
  hose_a_length: 1 m
  hose_a_inner_diameter: 10 mm
valve:
  rated_flow: 24 L/min
  rated_pressure_drop: 70 bar
  bandwidth_90deg: 60 Hz
  overlap: 0 %
  rated_voltage: 10 V
supply:
  supply_pressure: 160 bar
  tank_pressure: 2 bar
oil:
  bulk_modulus: 14000 bar
  leakage: 0 L/(min bar)
load:
  mass: 120 kg
  spring: 0 N/m
  damping: 200 N s/m
friction:
  stribeck:
    coulomb: 300 N
    static: 450 N
    stribeck_velocity: 5 mm/s
    viscous: 2 kN s/m
sensors:
  position_quantum: 1 um
  pressure_noise: 0.05 bar
)");
  const Datasheet d = ReadDatasheet(sheet);
  ASSERT_EQ(d.cylinders.size(), 1u);
  const CylinderDatasheet& c = d.cylinders[0];
  const double pi = 3.14159265358979323846;
  const double area = pi / 4 * (0.05 * 0.05 - 0.028 * 0.028);  // 1.348e-3 m^2
  EXPECT_DOUBLE_EQ(c.Value("area"), area);
  EXPECT_DOUBLE_EQ(c.Value("volume_a0"), 50e-6 + area * 0.1 + pi / 4 * 0.01 * 0.01 * 1.0);
  EXPECT_DOUBLE_EQ(c.Value("volume_b0"), 60e-6 + area * 0.1);
  EXPECT_DOUBLE_EQ(c.Value("flow_gain"), 24e-3 / 60 / std::sqrt(70e5));
  EXPECT_DOUBLE_EQ(c.Value("spool_omega"), 2 * pi * 60);
  EXPECT_DOUBLE_EQ(c.Value("spool_zeta"), 0.7);  // the documented default
  EXPECT_DOUBLE_EQ(c.Value("supply_pressure"), 160e5);
  EXPECT_DOUBLE_EQ(c.Value("tank_pressure"), 2e5);
  EXPECT_DOUBLE_EQ(c.Value("bulk_modulus"), 1.4e9);
  EXPECT_DOUBLE_EQ(c.Value("sigma2"), 2000);
  EXPECT_DOUBLE_EQ(c.Value("v_stribeck"), 0.005);
  // Bristles from the Stribeck curve: the seed's presliding displacement and damping ratio.
  EXPECT_DOUBLE_EQ(c.Value("sigma0"), 450 / (200.0 / 5880.0));
  EXPECT_DOUBLE_EQ(c.Value("sigma1"), 0.11 * 2 * std::sqrt(c.Value("sigma0") * 120));
  EXPECT_DOUBLE_EQ(c.Value("sensor_position_quantum"), 1e-6);
  EXPECT_DOUBLE_EQ(c.Value("sensor_pressure_std"), 5e3);
  EXPECT_DOUBLE_EQ(c.Value("stroke"), 0.1);
  const std::string mjcf = WriteMjcf(d);
  EXPECT_NE(mjcf.find("valve.rated_flow 24 L/min (line 12) at valve.rated_pressure_drop 70 bar "
                      "(line 13)"),
            std::string::npos)
      << mjcf;
  EXPECT_NE(mjcf.find("default 0.11 * 2 sqrt(sigma0 M)"), std::string::npos);
  // The model loads, and its plant is the sheet's.
  const auto plant = Plant::FromFile(dir.Write("rig.xml", mjcf));
  EXPECT_NEAR(plant->parameters().mass, 120, 1e-9);
  EXPECT_NEAR(plant->parameters().flow_gain, c.Value("flow_gain"), 1e-5 * c.Value("flow_gain"));
  EXPECT_NEAR(plant->parameters().stroke, 0.1, 1e-12);
}

TEST(DatasheetModelTest, SeveralCylindersAreNamedAsModelsWithSeveralAre) {
  test::TempDir dir;
  std::string one = SeedText();
  one = one.substr(one.find("cylinder:"));  // the sections of one cylinder
  std::string indented;
  std::istringstream lines(one);
  for (std::string line; std::getline(lines, line);) indented += "    " + line + "\n";
  const std::string sheet =
      dir.Write("two.yaml", "model: pair\ncylinders:\n  left:\n    mounting: vertical\n" +
                                indented + "  right:\n" + indented);
  const std::string model = dir.Write("two.xml", WriteMjcf(ReadDatasheet(sheet)));
  const auto plant = Plant::FromFile(model);
  ASSERT_EQ(plant->cylinders(), 2);
  EXPECT_EQ(plant->cylinder_name(0), "left");
  EXPECT_EQ(plant->cylinder_name(1), "right");
  EXPECT_EQ(plant->parameters(1).flow_gain, 3.56e-7);
  // The vertical one carries its load against gravity: with the valve shut it sinks.
  plant->Reset();
  plant->AdvanceVoltages({0, 0}, 0.2);
  EXPECT_LT(plant->Truth(0).y, plant->Truth(1).y - 1e-6);
}

struct BadSheet {
  const char* what;
  const char* line_pattern;  // the seed's line to change
  const char* replacement;
  const char* fragment;  // in the error, after "FILE:LINE: "
  const char* line_of;   // the error's line is that of this text in the changed sheet
};

TEST(DatasheetModelTest, AMissingUnitlessOrWronglyUnittedFigureExits2WithItsLine) {
  const BadSheet cases[] = {
      {"missing", "  rated_flow: 39.9609 L/min\\n", "", "valve.rated_flow is missing", "valve:"},
      {"no unit", "rated_flow: 39.9609 L/min", "rated_flow: 39.9609",
       "valve.rated_flow: '39.9609' has no unit; give one of m^3/s, L/min", "rated_flow:"},
      {"wrong unit", "supply_pressure: 100 bar", "supply_pressure: 100 mm",
       "supply.supply_pressure: unit 'mm' of '100 mm' is not one of Pa, kPa, MPa, bar",
       "supply_pressure:"},
      {"not a figure", "  overlap: 2 %", "  overlap: 2 %\n  colour: red",
       "valve.colour is not a datasheet figure", "colour:"},
      {"single rod", "rod: double", "rod: single", "a single-rod cylinder is not modelled", "rod:"},
  };
  test::TempDir dir;
  for (const BadSheet& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string text = SeedWith(c.line_pattern, c.replacement);
    ASSERT_NE(text, SeedText());
    const std::string sheet = dir.Write("bad.yaml", text);
    const std::string out = dir.Path("bad.xml");
    const test::ProgramResult run = test::RunToEnd(test::BinPath("nhms-model"), {sheet, "-o", out});
    test::ExpectOneLineError(
        run, "nhms-model", 2,
        {sheet + ":" + std::to_string(LineOf(text, c.line_of)) + ": ", c.fragment});
    EXPECT_FALSE(std::ifstream(out).good()) << "a refused sheet leaves no model";
  }
}

}  // namespace
}  // namespace nhms
