// Plant-parameter overrides: by name, as a factor or a value, checked like the model file; none
// leaves the plant exactly as loaded.

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/plant/model_names.h"
#include "nhms/plant/plant.h"

#include "plant_test_support.h"

namespace nhms::test {
namespace {

constexpr double kPeriod = 0.005;  // s
using Kind = ParameterOverride::Kind;

std::string ModelPath() { return std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml"; }

// A voltage that moves the load through friction reversals and a pressure transient.
double Voltage(double t) { return 2.0 * std::sin(2.0 * M_PI * 1.5 * t) + (t > 0.3 ? 1.0 : 0.0); }

std::vector<PlantState> Trace(const PlantOverrides& overrides) {
  const auto plant = Plant::FromFile(ModelPath(), overrides);
  return RunOpenLoop(*plant, kPeriod, 120, Voltage);
}

bool BitIdentical(const std::vector<PlantState>& a, const std::vector<PlantState>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (auto field : {&PlantState::y, &PlantState::v, &PlantState::z, &PlantState::x_v,
                       &PlantState::w_v, &PlantState::p_a, &PlantState::p_b}) {
      if (std::memcmp(&(a[k].*field), &(b[k].*field), sizeof(double)) != 0) return false;
    }
  }
  return true;
}

std::string ErrorOf(const PlantOverrides& overrides) {
  try {
    Plant::FromFile(ModelPath(), overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PlantOverrides, AnUnknownNameIsRefusedNamingIt) {
  const std::string error = ErrorOf({{"bulk_modulos", Kind::kFactor, 2}});
  EXPECT_NE(error.find(ModelPath()), std::string::npos) << error;
  EXPECT_NE(error.find("override 'bulk_modulos' is not a parameter"), std::string::npos) << error;
}

TEST(PlantOverrides, ValuesAreCheckedLikeTheModelFile) {
  EXPECT_NE(ErrorOf({{"mass", Kind::kFactor, -1}}).find("mass of body 'load' must be > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"leakage", Kind::kValue, -1e-12}}).find("'leakage' must be >= 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"flow_gain", Kind::kFactor, NAN}}).find("must be finite"), std::string::npos);
}

TEST(PlantOverrides, FactorTwoOnMassGivesBodyMass82) {
  const auto plant = Plant::FromFile(ModelPath(), {{"mass", Kind::kFactor, 2}});
  const mjModel* m = plant->model();
  const int body = m->jnt_bodyid[mj_name2id(m, mjOBJ_JOINT, "piston")];
  EXPECT_EQ(m->body_mass[body], 82.0);
  EXPECT_EQ(plant->parameters().mass, 82.0);  // body_subtreemass, recomputed by mj_setConst
  EXPECT_EQ(ModelParameter(m, "mass", ModelPath()), 82.0);
}

TEST(PlantOverrides, AValueReplacesAndAFactorScales) {
  const auto plant = Plant::FromFile(ModelPath(), {{"supply_pressure", Kind::kValue, 70e5},
                                                   {"stiffness", Kind::kFactor, 0.5},
                                                   {"damping", Kind::kValue, 250},
                                                   {"f_static", Kind::kFactor, 2}});
  EXPECT_EQ(plant->parameters().supply_pressure, 70e5);
  EXPECT_EQ(plant->parameters().stiffness, 32500.0);
  EXPECT_EQ(plant->parameters().damping, 250.0);
  EXPECT_EQ(plant->parameters().f_static, 400.0);
  EXPECT_EQ(plant->parameters().f_coulomb, 100.0);
}

TEST(PlantOverrides, NoneLeavesTheTraceBitIdenticalAndBulkModulusChangesIt) {
  const auto nominal = Trace({});
  const auto plant = Plant::FromFile(ModelPath());
  EXPECT_TRUE(BitIdentical(nominal, RunOpenLoop(*plant, kPeriod, 120, Voltage)));
  // Overrides that change nothing recompute the same derived constants.
  EXPECT_TRUE(BitIdentical(
      nominal, Trace({{"mass", Kind::kFactor, 1}, {"bulk_modulus", Kind::kFactor, 1}})));
  const auto stiffer = Trace({{"bulk_modulus", Kind::kFactor, 1.5}});
  EXPECT_FALSE(BitIdentical(nominal, stiffer));
  EXPECT_GT(std::abs(stiffer.back().p_a - nominal.back().p_a), 1.0);  // Pa
}

}  // namespace
}  // namespace nhms::test
