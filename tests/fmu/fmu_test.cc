// The FMU's FMI 2.0 functions in process (src/nhms/fmu/, docs/fmu.md), linked as the static
// nhms_fmu: an instance steps exactly as the Plant does, instances are independent of each other,
// a state taken rolls back bit for bit, a parameter tuned between steps continues the run, and
// every bad call is fmi2Error with a logged line.

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <fmi2Functions.h>
#include <gtest/gtest.h>

#include "nhms/fmu/fmu_variables.h"
#include "nhms/fmu/model_description.h"
#include "nhms/plant/plant.h"

namespace nhms {
namespace {

std::vector<std::string> logged;  // the messages the FMU logged, this test's

void Logger(fmi2ComponentEnvironment, fmi2String, fmi2Status status, fmi2String, fmi2String format,
            ...) {
  char text[2048];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  if (status == fmi2Error) logged.emplace_back(text);
}

const fmi2CallbackFunctions kCallbacks = {Logger, nullptr, nullptr, nullptr, nullptr};

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// An extracted FMU's resources/ for `model` (what fmi2Instantiate is pointed at).
class FmuTest : public ::testing::Test {
 public:
  void SetUp() override {
    logged.clear();
    dir_ = std::filesystem::temp_directory_path() /
           ("nhms_fmu_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_ / "resources");
    UseModel(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void UseModel(const std::string& path) {
    model_path_ = path;
    std::filesystem::copy_file(path, dir_ / "resources" / kFmuModelResource,
                               std::filesystem::copy_options::overwrite_existing);
    guid_ = FmuGuid(ReadText(path));
    variables_ = FmuVariables(*Plant::FromFile(path));
  }
  std::string ResourceUri() const { return "file://" + (dir_ / "resources").string(); }

  fmi2Component Instantiate(const char* name) {
    return fmi2Instantiate(name, fmi2CoSimulation, guid_.c_str(), ResourceUri().c_str(),
                           &kCallbacks, fmi2False, fmi2False);
  }
  // Instantiated, its parameters set, initialised.
  fmi2Component Started(const char* name, const std::vector<std::pair<std::string, double>>& set) {
    fmi2Component c = Instantiate(name);
    EXPECT_NE(c, nullptr);
    EXPECT_EQ(fmi2SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0), fmi2OK);
    EXPECT_EQ(fmi2EnterInitializationMode(c), fmi2OK);
    for (const auto& [variable, value] : set) {
      const fmi2ValueReference vr = Reference(variable);
      EXPECT_EQ(fmi2SetReal(c, &vr, 1, &value), fmi2OK);
    }
    EXPECT_EQ(fmi2ExitInitializationMode(c), fmi2OK);
    return c;
  }
  fmi2ValueReference Reference(const std::string& name) const {
    for (const FmuVariable& v : variables_) {
      if (v.name == name) return v.value_reference;
    }
    ADD_FAILURE() << "no variable " << name;
    return 0;
  }
  double Get(fmi2Component c, const std::string& name) const {
    const fmi2ValueReference vr = Reference(name);
    double value = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(fmi2GetReal(c, &vr, 1, &value), fmi2OK);
    return value;
  }
  fmi2Status Set(fmi2Component c, const std::string& name, double value) const {
    const fmi2ValueReference vr = Reference(name);
    return fmi2SetReal(c, &vr, 1, &value);
  }

  std::filesystem::path dir_;
  std::string model_path_, guid_;
  std::vector<FmuVariable> variables_;
};

constexpr double kPeriod = 0.005;  // s, nhms's control period: 20 MuJoCo steps

// A voltage that moves the load through the stroke and back, against both friction regimes.
double Voltage(int k) { return 3.0 * std::sin(0.07 * k) + (k % 40 < 20 ? 0.5 : -0.5); }

struct Sample {
  double y, v, p_a, p_b, x_v;
  bool operator==(const Sample& o) const {
    return y == o.y && v == o.v && p_a == o.p_a && p_b == o.p_b && x_v == o.x_v;
  }
};

Sample Outputs(const FmuTest& t, fmi2Component c) {
  return {t.Get(c, "y"), t.Get(c, "v"), t.Get(c, "p_a"), t.Get(c, "p_b"), t.Get(c, "x_v")};
}

void StepWith(const FmuTest& t, fmi2Component c, int k) {
  ASSERT_EQ(t.Set(c, "u", Voltage(k)), fmi2OK);
  ASSERT_EQ(fmi2DoStep(c, k * kPeriod, kPeriod, fmi2True), fmi2OK) << logged.back();
}

// The run of one instance alone: its samples after each of n periods.
std::vector<Sample> RunAlone(FmuTest& t, double mass, int n) {
  fmi2Component c = t.Started("alone", {{"mass", mass}});
  std::vector<Sample> samples;
  for (int k = 0; k < n; ++k) {
    StepWith(t, c, k);
    samples.push_back(Outputs(t, c));
  }
  fmi2FreeInstance(c);
  return samples;
}

TEST_F(FmuTest, StepsExactlyAsThePlantDoes) {
  fmi2Component c = Started("fmu", {});
  const std::unique_ptr<Plant> plant = Plant::FromFile(model_path_);
  for (int k = 0; k < 200; ++k) {
    StepWith(*this, c, k);
    plant->AdvanceVoltage(Voltage(k), kPeriod);
    const PlantState s = plant->Truth();
    ASSERT_EQ(Outputs(*this, c), (Sample{s.y, s.v, s.p_a, s.p_b, s.x_v})) << "period " << k;
    ASSERT_EQ(Get(c, "p_l"), s.p_a - s.p_b);
  }
  // The run moved the load and pressed the chambers: a comparison of something.
  EXPECT_GT(std::abs(Get(c, "p_l")), 1e5);
  fmi2FreeInstance(c);
}

TEST_F(FmuTest, TwoInstancesOfOtherMassesInterleavedEachEqualTheirRunAlone) {
  const int n = 200;
  const std::vector<Sample> light = RunAlone(*this, 41, n), heavy = RunAlone(*this, 80, n);
  fmi2Component a = Started("light", {{"mass", 41}});
  fmi2Component b = Started("heavy", {{"mass", 80}});
  for (int k = 0; k < n; ++k) {
    StepWith(*this, a, k);
    StepWith(*this, b, k);
    ASSERT_EQ(Outputs(*this, a), light[k]) << "period " << k;
    ASSERT_EQ(Outputs(*this, b), heavy[k]) << "period " << k;
  }
  // The masses made a difference the comparison could see.
  EXPECT_GT(std::abs(light.back().y - heavy.back().y), 1e-5);
  fmi2FreeInstance(a);
  fmi2FreeInstance(b);
}

TEST_F(FmuTest, AStateTakenRollsBackToABitIdenticalContinuation) {
  fmi2Component c = Started("fmu", {});
  // Pressed into the end stop at +0.05 m, where MuJoCo's constraint solver (its warm start part
  // of the state) holds the load.
  const double push = 8;
  ASSERT_EQ(Set(c, "u", push), fmi2OK);
  ASSERT_EQ(fmi2DoStep(c, 0, 0.2, fmi2True), fmi2OK);
  ASSERT_GT(Get(c, "y"), 0.05);
  for (int k = 40; k < 50; ++k) StepWith(*this, c, k);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(c, &state), fmi2OK);
  std::vector<Sample> first;
  for (int k = 50; k < 150; ++k) {
    StepWith(*this, c, k);
    first.push_back(Outputs(*this, c));
  }
  ASSERT_EQ(fmi2SetFMUstate(c, state), fmi2OK);
  for (int k = 50; k < 150; ++k) {
    StepWith(*this, c, k);
    ASSERT_EQ(Outputs(*this, c), first[k - 50]) << "period " << k;
  }

  // Serialised and read back into another instance: the same continuation again.
  size_t size = 0;
  ASSERT_EQ(fmi2SerializedFMUstateSize(c, state, &size), fmi2OK);
  std::vector<fmi2Byte> bytes(size);
  ASSERT_EQ(fmi2SerializeFMUstate(c, state, bytes.data(), size), fmi2OK);
  fmi2Component other = Started("other", {});
  fmi2FMUstate copy = nullptr;
  ASSERT_EQ(fmi2DeSerializeFMUstate(other, bytes.data(), size, &copy), fmi2OK);
  ASSERT_EQ(fmi2SetFMUstate(other, copy), fmi2OK);
  for (int k = 50; k < 150; ++k) {
    StepWith(*this, other, k);
    ASSERT_EQ(Outputs(*this, other), first[k - 50]) << "period " << k;
  }
  // The parameters are part of the state: an instance of another mass set to it continues the
  // same run, with the state's mass.
  fmi2Component heavy = Started("heavy", {{"mass", 80}});
  ASSERT_EQ(fmi2SetFMUstate(heavy, copy), fmi2OK);
  EXPECT_EQ(Get(heavy, "mass"), 41.0);
  for (int k = 50; k < 150; ++k) {
    StepWith(*this, heavy, k);
    ASSERT_EQ(Outputs(*this, heavy), first[k - 50]) << "period " << k;
  }
  EXPECT_EQ(fmi2FreeFMUstate(c, &state), fmi2OK);
  EXPECT_EQ(fmi2FreeFMUstate(other, &copy), fmi2OK);
  fmi2FreeInstance(c);
  fmi2FreeInstance(other);
  fmi2FreeInstance(heavy);
}

TEST_F(FmuTest, ABadGuidOrMissingResourcesAreLoggedAndNoInstance) {
  EXPECT_EQ(fmi2Instantiate("x", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}",
                            ResourceUri().c_str(), &kCallbacks, fmi2False, fmi2False),
            nullptr);
  ASSERT_EQ(logged.size(), 1u);
  EXPECT_NE(logged[0].find("GUID {00000000-0000-0000-0000-000000000000} is not this FMU's"),
            std::string::npos)
      << logged[0];
  std::filesystem::remove(dir_ / "resources" / kFmuModelResource);
  EXPECT_EQ(Instantiate("x"), nullptr);
  ASSERT_EQ(logged.size(), 2u);
  EXPECT_NE(logged[1].find("cannot read the FMU's model"), std::string::npos) << logged[1];
  EXPECT_EQ(fmi2Instantiate("x", fmi2ModelExchange, guid_.c_str(), ResourceUri().c_str(),
                            &kCallbacks, fmi2False, fmi2False),
            nullptr);
  ASSERT_EQ(logged.size(), 3u);
  EXPECT_NE(logged[2].find("co-simulation only"), std::string::npos) << logged[2];
}

TEST_F(FmuTest, AParameterOutOfItsRangeIsLoggedWithItsName) {
  fmi2Component c = Instantiate("x");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(Set(c, "bulk_modulus", -1), fmi2Error);
  ASSERT_EQ(logged.size(), 1u);
  EXPECT_NE(logged[0].find("parameter 'bulk_modulus' must be >= 0"), std::string::npos);
  // The model's own bound: the overlap is a fraction of the stroke, below 1.
  ASSERT_EQ(fmi2EnterInitializationMode(c), fmi2OK);
  ASSERT_EQ(Set(c, "overlap", 1.5), fmi2OK);
  EXPECT_EQ(fmi2ExitInitializationMode(c), fmi2Error);
  ASSERT_EQ(logged.size(), 2u);
  EXPECT_NE(logged[1].find("custom numeric 'overlap' must be in [0, 1) (got 1.5)"),
            std::string::npos)
      << logged[1];
  ASSERT_EQ(Set(c, "overlap", 0.02), fmi2OK);
  ASSERT_EQ(fmi2ExitInitializationMode(c), fmi2OK);
  fmi2FreeInstance(c);
}

TEST_F(FmuTest, AParameterTunedBetweenStepsContinuesFromTheStateWithItsNewValue) {
  fmi2Component c = Started("tuned", {});
  const std::unique_ptr<Plant> before = Plant::FromFile(model_path_);
  for (int k = 0; k < 50; ++k) {
    StepWith(*this, c, k);
    before->AdvanceVoltage(Voltage(k), kPeriod);
  }
  // Refused between steps: nothing changes.
  EXPECT_EQ(Set(c, "overlap", 1.5), fmi2Error);
  EXPECT_NE(logged.back().find("custom numeric 'overlap' must be in [0, 1)"), std::string::npos)
      << logged.back();
  EXPECT_EQ(Get(c, "overlap"), 0.02);
  ASSERT_EQ(Set(c, "mass", 80), fmi2OK);
  // What tuning means: the heavier plant from the lighter one's state.
  const std::unique_ptr<Plant> after =
      Plant::FromFile(model_path_, {{"mass", ParameterOverride::Kind::kValue, 80}});
  after->Restore(before->Save());
  for (int k = 50; k < 150; ++k) {
    StepWith(*this, c, k);
    after->AdvanceVoltage(Voltage(k), kPeriod);
    before->AdvanceVoltage(Voltage(k), kPeriod);
    const PlantState s = after->Truth();
    ASSERT_EQ(Outputs(*this, c), (Sample{s.y, s.v, s.p_a, s.p_b, s.x_v})) << "period " << k;
  }
  EXPECT_GT(std::abs(after->Truth().y - before->Truth().y), 1e-5);  // the mass made a difference
  fmi2FreeInstance(c);
}

TEST_F(FmuTest, ANanInputOrAStepOffTheGridIsRefusedAndTheRunGoesOn) {
  fmi2Component c = Started("x", {});
  EXPECT_EQ(Set(c, "u", std::numeric_limits<double>::quiet_NaN()), fmi2Error);
  EXPECT_NE(logged.back().find("'u' must be finite"), std::string::npos) << logged.back();
  EXPECT_EQ(Set(c, "y", 0.01), fmi2Error);
  EXPECT_NE(logged.back().find("'y' is an output"), std::string::npos) << logged.back();
  EXPECT_EQ(fmi2DoStep(c, 0, 0.0013, fmi2True), fmi2Error);
  EXPECT_NE(logged.back().find("0.0013 s is not a whole number of the model's timestep: allowed "
                               "are n x 0.00025 s"),
            std::string::npos)
      << logged.back();
  EXPECT_EQ(fmi2DoStep(c, 0.5, kPeriod, fmi2True), fmi2Error);
  EXPECT_NE(logged.back().find("is not the instance's time 0 s"), std::string::npos);
  const fmi2ValueReference past_the_end = static_cast<fmi2ValueReference>(variables_.size());
  double value = 0;
  EXPECT_EQ(fmi2GetReal(c, &past_the_end, 1, &value), fmi2Error);
  EXPECT_NE(logged.back().find("is no variable of this FMU"), std::string::npos);
  EXPECT_EQ(fmi2GetReal(c, nullptr, 1, &value), fmi2Error);
  EXPECT_NE(logged.back().find("must not be NULL"), std::string::npos);
  EXPECT_EQ(logged.size(), 6u);
  // Nothing refused changed the instance: it steps on from rest with the valve closed.
  ASSERT_EQ(fmi2DoStep(c, 0, kPeriod, fmi2True), fmi2OK);
  EXPECT_EQ(Get(c, "y"), 0.0);
  fmi2FreeInstance(c);
}

TEST_F(FmuTest, EachCylinderOfTheGantryHasItsInputsAndOutputs) {
  UseModel(std::string(NHMS_SOURCE_DIR) + "/models/gantry.xml");
  fmi2Component c = Started("gantry", {{"z_axis/mass", 60}});
  const std::unique_ptr<Plant> plant =
      Plant::FromFile(model_path_, {{"z_axis/mass", ParameterOverride::Kind::kValue, 60}});
  for (int k = 0; k < 100; ++k) {
    ASSERT_EQ(Set(c, "x_axis/u", Voltage(k)), fmi2OK);
    ASSERT_EQ(Set(c, "z_axis/u", 2.0), fmi2OK);
    ASSERT_EQ(Set(c, "z_axis/f_ext", 100.0), fmi2OK);
    ASSERT_EQ(fmi2DoStep(c, k * kPeriod, kPeriod, fmi2True), fmi2OK);
    plant->SetExternalForce(1, 100.0);
    plant->AdvanceVoltages({Voltage(k), 2.0}, kPeriod);
    ASSERT_EQ(Get(c, "x_axis/y"), plant->Truth(0).y);
    ASSERT_EQ(Get(c, "z_axis/y"), plant->Truth(1).y);
    ASSERT_EQ(Get(c, "z_axis/p_l"), plant->Truth(1).p_a - plant->Truth(1).p_b);
  }
  EXPECT_GT(Get(c, "z_axis/y"), 0.001);  // 2 V lifts the head
  fmi2FreeInstance(c);
}

}  // namespace
}  // namespace nhms
