// Sensor noise and quantisation as model parameters (custom numerics sensor_*): off by default,
// validated with the other parameters, seeded, and sweepable like any other numeric.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/plant/plant.h"

#include "plant_test_support.h"
#include "support/model_text.h"
#include "support/temp_dir.h"

namespace nhms::test {
namespace {

constexpr double kPeriod = 0.005;  // s
using Kind = ParameterOverride::Kind;

std::string ModelPath() { return std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml"; }

std::vector<SensorSample> Samples(const PlantOverrides& overrides) {
  const auto plant = Plant::FromFile(ModelPath(), overrides);
  std::vector<SensorSample> samples;
  for (int k = 0; k < 100; ++k) {
    plant->AdvanceVoltage(1.5 * std::sin(0.05 * k), kPeriod);
    samples.push_back(plant->Sense());
  }
  return samples;
}

const PlantOverrides kNoisy = {{"sensor_position_std", Kind::kValue, 1e-6},
                               {"sensor_velocity_std", Kind::kValue, 1e-3},
                               {"sensor_pressure_std", Kind::kValue, 5e3}};

TEST(SensorParameters, OffByDefault) {
  const auto plant = Plant::FromFile(ModelPath());
  const SensorNoise& n = plant->parameters().sensor_noise;
  for (double x : {n.position_std, n.velocity_std, n.pressure_std, n.position_quantum,
                   n.velocity_quantum, n.pressure_quantum}) {
    EXPECT_EQ(x, 0.0);
  }
  EXPECT_EQ(n.seed, 1u);
  plant->AdvanceVoltage(1.0, kPeriod);
  const SensorSample s = plant->Sense();
  const PlantState truth = plant->Truth();
  EXPECT_EQ(s.y, truth.y);
  EXPECT_EQ(s.v, truth.v);
  EXPECT_EQ(s.p_a, truth.p_a);
  EXPECT_EQ(s.p_b, truth.p_b);
}

TEST(SensorParameters, AModelWithoutThemHasIdealSensors) {
  std::string text = test::DefaultModelText();
  for (const char* name :
       {"sensor_position_std", "sensor_velocity_std", "sensor_pressure_std",
        "sensor_position_quantum", "sensor_velocity_quantum", "sensor_pressure_quantum"}) {
    text = test::Replace(text, std::string("<numeric name=\"") + name + "\" data=\"0\"/>", "");
  }
  text = test::Replace(text, "<numeric name=\"sensor_seed\" data=\"1\"/>", "");
  const test::TempDir dir;
  const auto plant = PlantFromText(dir, text);
  plant->AdvanceVoltage(1.0, kPeriod);
  EXPECT_EQ(plant->Sense().y, plant->Truth().y);
  EXPECT_EQ(plant->parameters().sensor_noise.seed, 1u);
}

TEST(SensorParameters, NegativeOrNonFiniteValuesAreRefused) {
  const test::TempDir dir;
  for (const char* name : {"sensor_position_std", "sensor_pressure_quantum"}) {
    for (const char* bad : {"-1e-6", "nan", "inf"}) {
      try {
        PlantFromText(dir, test::WithNumeric(test::DefaultModelText(), name, bad));
        ADD_FAILURE() << name << " = " << bad << " was accepted";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(std::string("custom numeric '") + name + "' must be"),
                  std::string::npos)
            << e.what();
      }
    }
  }
  for (const char* bad : {"1.5", "-1", "4294967296"}) {
    try {
      PlantFromText(dir, test::WithNumeric(test::DefaultModelText(), "sensor_seed", bad));
      ADD_FAILURE() << "sensor_seed = " << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("custom numeric 'sensor_seed' must be"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(SensorParameters, TheSameSeedRepeatsAnotherDoesNot) {
  const auto a = Samples(kNoisy), b = Samples(kNoisy);
  PlantOverrides other_seed = kNoisy;
  other_seed.push_back({"sensor_seed", Kind::kValue, 2});
  const auto c = Samples(other_seed);
  const auto exact = Samples({});
  int differ = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].y, b[k].y);
    EXPECT_EQ(a[k].v, b[k].v);
    EXPECT_EQ(a[k].p_a, b[k].p_a);
    EXPECT_EQ(a[k].p_b, b[k].p_b);
    differ += a[k].y != c[k].y;
    EXPECT_NE(a[k].p_a, exact[k].p_a);
  }
  EXPECT_GT(differ, 90);
}

TEST(SensorParameters, APositionQuantumOf1umPutsPositionsOnThe1umGrid) {
  const auto samples = Samples({{"sensor_position_quantum", Kind::kValue, 1e-6}});
  const auto exact = Samples({});
  double largest_step = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double quanta = samples[k].y / 1e-6;
    EXPECT_NEAR(quanta, std::round(quanta), 1e-6) << "y = " << samples[k].y;
    EXPECT_LE(std::abs(samples[k].y - exact[k].y), 0.5e-6 + 1e-15);
    EXPECT_EQ(samples[k].p_a, exact[k].p_a);
    largest_step = std::max(largest_step, std::abs(exact[k].y));
  }
  EXPECT_GT(largest_step, 1e-4);  // the load moved over many quanta
}

}  // namespace
}  // namespace nhms::test
