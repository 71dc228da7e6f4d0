// The spec's plant cases: grid order (the last axis fastest), seeded random draws in the box,
// named cases combined with the swept part, and conflicts refused.

#include "nhms/sweep/sweep_cases.h"

#include <string>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/sweep/sweep_spec.h"

namespace nhms {
namespace {

TEST(SweepCases, AGridGivesEveryCombinationTheLastAxisFastest) {
  const SweepSpec spec = ParseSweepSpec(
      "controllers: [pi]\n"
      "grid:\n  mass: {factor: [0.5, 2]}\n  supply_pressure: {value: [70e5, 100e5, 140e5]}\n",
      "<test>");
  const auto cases = ExpandCases(spec);
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0].name, "mass x0.5, supply_pressure 7e+06");
  EXPECT_EQ(cases[1].name, "mass x0.5, supply_pressure 1e+07");
  EXPECT_EQ(cases[3].name, "mass x2, supply_pressure 7e+06");
  EXPECT_EQ(cases[5].overrides[1].amount, 140e5);
  EXPECT_EQ(cases[5].overrides[1].kind, ParameterOverride::Kind::kValue);
  EXPECT_EQ(ReportedParameters(spec), (std::vector<std::string>{"mass", "supply_pressure"}));
}

TEST(SweepCases, RandomDrawsAreSeededAndInTheBox) {
  const std::string text =
      "controllers: [pi]\n"
      "random: {count: 50, seed: SEED, box: {mass: {factor: [0.5, 4]}, leakage: {factor: [1, "
      "10]}}}\n";
  const auto draws = [&](const char* seed) {
    std::string t = text;
    t.replace(t.find("SEED"), 4, seed);
    return ExpandCases(ParseSweepSpec(t, "<test>"));
  };
  const auto a = draws("7"), b = draws("7"), c = draws("8");
  ASSERT_EQ(a.size(), 50u);
  EXPECT_EQ(a[0].name, "random 1");
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].overrides[0].amount, b[k].overrides[0].amount);
    EXPECT_GE(a[k].overrides[0].amount, 0.5);
    EXPECT_LT(a[k].overrides[0].amount, 4.0);
    EXPECT_GE(a[k].overrides[1].amount, 1.0);
    EXPECT_LT(a[k].overrides[1].amount, 10.0);
  }
  EXPECT_NE(a[0].overrides[0].amount, c[0].overrides[0].amount);
}

TEST(SweepCases, NamedCasesEachTakeTheWholeGrid) {
  const SweepSpec spec = ParseSweepSpec(
      "controllers: [pi]\n"
      "cases:\n  - name: nominal\n  - name: noisy\n    set: {sensor_pressure_std: {value: 5e3}}\n"
      "grid:\n  mass: {factor: [1, 2]}\n",
      "<test>");
  const auto cases = ExpandCases(spec);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[0].name, "nominal: mass x1");
  EXPECT_EQ(cases[3].name, "noisy: mass x2");
  EXPECT_EQ(cases[3].overrides.size(), 2u);
  EXPECT_EQ(ReportedParameters(spec), (std::vector<std::string>{"mass", "sensor_pressure_std"}));
}

TEST(SweepCases, WithoutCasesOrGridTheNominalPlantAlone) {
  const auto cases = ExpandCases(ParseSweepSpec("controllers: [pi]\n", "<test>"));
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].name, "nominal");
  EXPECT_TRUE(cases[0].overrides.empty());
}

TEST(SweepCases, ACaseSettingASweptParameterIsRefused) {
  const SweepSpec spec = ParseSweepSpec(
      "controllers: [pi]\n"
      "cases:\n  - name: heavy\n    set: {mass: {factor: 2}}\n"
      "grid:\n  mass: {factor: [1, 2]}\n",
      "spec.yaml");
  try {
    ExpandCases(spec);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "spec.yaml: case 'heavy' sets 'mass', which the grid sweeps too");
  }
}

}  // namespace
}  // namespace nhms
