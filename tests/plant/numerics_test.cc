// Accuracy and isolation of the stepping: RK4's order on the whole 7-state ODE, the default step
// against a finer one, two plants side by side, repeatability, and the registry's neutral answers.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/plant/callback_registry.h"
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

constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriod = 0.005;  // s, 200 Hz

std::string DefaultModelPath() { return std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml"; }

std::string WithTimestep(const std::string& text, double timestep) {
  char step[64];
  std::snprintf(step, sizeof step, "timestep=\"%.17g\"", timestep);
  return Replace(text, "timestep=\"2.5e-4\"", step);
}

// The paper-like input of docs/model.md: about 2 V at 5 Hz.
double PaperLikeVoltage(double t) { return 2.0 * std::sin(2 * kPi * 5 * t); }

// Largest deviation over the run, each state scaled by its largest magnitude in `reference`.
double ScaledError(const std::vector<PlantState>& run, const std::vector<PlantState>& reference) {
  double y_scale = 0, v_scale = 0, p_scale = 0, z_scale = 0;
  for (const PlantState& s : reference) {
    y_scale = std::max(y_scale, std::abs(s.y));
    v_scale = std::max(v_scale, std::abs(s.v));
    z_scale = std::max(z_scale, std::abs(s.z));
    p_scale = std::max(p_scale, std::abs(s.p_a - s.p_b));
  }
  double error = 0;
  for (std::size_t k = 0; k < run.size(); ++k) {
    const PlantState& a = run[k];
    const PlantState& b = reference[k];
    error = std::max({error, std::abs(a.y - b.y) / y_scale, std::abs(a.v - b.v) / v_scale,
                      std::abs(a.z - b.z) / z_scale,
                      std::abs((a.p_a - a.p_b) - (b.p_a - b.p_b)) / p_scale});
  }
  return error;
}

// Halving the step shrinks the error 16x: MuJoCo's RK4 integrates all seven states, plugin states
// included, at every stage (an Euler side-step for act would show order 1). The run keeps off the
// few non-smooth points of the model (spool inside the overlap, v = 0 in |v|): the spool starts
// open, the voltage stays positive, the load starts from rest and speeds up. The voltage changes
// only at control periods, which every step size here divides.
TEST(Numerics, HalvingTheStepShrinksTheErrorSixteenfold) {
  const TempDir dir;
  const auto run = [&](double timestep) {
    const auto plant = PlantFromText(dir, WithTimestep(DefaultModelText(), timestep));
    PlantState start = plant->Truth();
    start.x_v = 0.15;
    plant->SetState(start);
    return RunOpenLoop(*plant, kPeriod, 20,
                       [](double t) { return 1.5 + 0.5 * std::sin(2 * kPi * 5 * t); });
  };
  const auto reference = run(1.25e-5);
  const double e1 = ScaledError(run(1e-3), reference);
  const double e2 = ScaledError(run(5e-4), reference);
  const double e3 = ScaledError(run(2.5e-4), reference);
  const double order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
  std::printf("scaled errors at h = 1, 0.5, 0.25 ms: %.3g %.3g %.3g; orders %.3f %.3f\n", e1, e2,
              e3, order12, order23);
  EXPECT_GT(order12, 3.5);
  EXPECT_LT(order12, 4.5);
  EXPECT_GT(order23, 3.5);
  EXPECT_LT(order23, 4.5);
}

// The default step (0.25 ms, docs/step_size.md) against a tenth of it on the paper-like input,
// through every non-smooth point the model has (overlap, reversals, the Stribeck region): the
// position agrees to 1e-8 m on a motion of 8 mm, the load pressure to 20 Pa (0.2 mbar) on 5.7 bar
// (measured: 5.9e-9 m, 3.3 Pa).
TEST(Numerics, DefaultStepAgreesWithATenTimesSmallerOne) {
  const TempDir dir;
  const auto coarse_plant = Plant::FromFile(DefaultModelPath());
  const auto fine_plant =
      PlantFromText(dir, WithTimestep(DefaultModelText(), coarse_plant->timestep() / 10));
  const auto coarse = RunOpenLoop(*coarse_plant, kPeriod, 200, PaperLikeVoltage);
  const auto fine = RunOpenLoop(*fine_plant, kPeriod, 200, PaperLikeVoltage);
  double dy = 0, dp = 0, y_max = 0, p_max = 0;
  for (std::size_t k = 0; k < coarse.size(); ++k) {
    dy = std::max(dy, std::abs(coarse[k].y - fine[k].y));
    dp = std::max(dp, std::abs((coarse[k].p_a - coarse[k].p_b) - (fine[k].p_a - fine[k].p_b)));
    y_max = std::max(y_max, std::abs(fine[k].y));
    p_max = std::max(p_max, std::abs(fine[k].p_a - fine[k].p_b));
  }
  std::printf(
      "default vs 1/10 step: max |dy| = %.3g m (of %.3g m), max |dp_L| = %.3g Pa (of %.3g Pa)\n",
      dy, y_max, dp, p_max);
  EXPECT_GT(y_max, 3e-3);
  EXPECT_LT(dy, 1e-8);
  EXPECT_LT(dp, 20);
}

void ExpectIdentical(const std::vector<PlantState>& a, const std::vector<PlantState>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(std::memcmp(&a[k], &b[k], sizeof(PlantState)), 0) << "sample " << k;
  }
}

// Two different plants in one process, stepped in turn, give bit for bit what each gives alone:
// the registry routes each model's callbacks to its own plugins. Also from two threads at once.
TEST(Numerics, TwoPlantsInOneProcessDoNotDisturbEachOther) {
  const TempDir dir;
  const std::string heavy = Replace(DefaultModelText(), "mass=\"41\"", "mass=\"60\"");
  const auto voltage_b = [](double t) { return -1.0 + std::cos(2 * kPi * 3 * t); };
  const int periods = 100;

  const auto alone_a =
      RunOpenLoop(*Plant::FromFile(DefaultModelPath()), kPeriod, periods, PaperLikeVoltage);
  const auto alone_b = RunOpenLoop(*PlantFromText(dir, heavy), kPeriod, periods, voltage_b);

  const auto plant_a = Plant::FromFile(DefaultModelPath());
  const auto plant_b = PlantFromText(dir, heavy, "heavy.xml");
  std::vector<PlantState> a, b;
  for (int k = 0; k < periods; ++k) {
    plant_a->AdvanceVoltage(PaperLikeVoltage(k * kPeriod), kPeriod);
    plant_b->AdvanceVoltage(voltage_b(k * kPeriod), kPeriod);
    a.push_back(plant_a->Truth());
    b.push_back(plant_b->Truth());
  }
  ExpectIdentical(a, alone_a);
  ExpectIdentical(b, alone_b);

  std::vector<PlantState> threaded_a, threaded_b;
  std::thread thread_a([&] {
    threaded_a =
        RunOpenLoop(*Plant::FromFile(DefaultModelPath()), kPeriod, periods, PaperLikeVoltage);
  });
  std::thread thread_b([&] {
    threaded_b = RunOpenLoop(*Plant::FromFile(dir.Path("heavy.xml")), kPeriod, periods, voltage_b);
  });
  thread_a.join();
  thread_b.join();
  ExpectIdentical(threaded_a, alone_a);
  ExpectIdentical(threaded_b, alone_b);
}

// The same run twice is bit-identical, in a fresh plant and after Reset of a used one.
TEST(Numerics, SameRunTwiceIsBitIdentical) {
  const auto first =
      RunOpenLoop(*Plant::FromFile(DefaultModelPath()), kPeriod, 200, PaperLikeVoltage);
  const auto plant = Plant::FromFile(DefaultModelPath());
  ExpectIdentical(RunOpenLoop(*plant, kPeriod, 200, PaperLikeVoltage), first);
  plant->Reset();
  ExpectIdentical(RunOpenLoop(*plant, kPeriod, 200, PaperLikeVoltage), first);
}

// Models nobody registered (e.g. one MuJoCo is compiling) get no answer (no rate, no force), and
// such a model steps as a bare load.
TEST(Numerics, RegistryAnswersUnknownModelsNeutrally) {
  const auto plant = Plant::FromFile(DefaultModelPath());  // installs the callback
  ASSERT_EQ(mjcb_passive, &CallbackRegistry::PassiveForce);
  char error[1000];
  mjModel* bare = mj_loadXML(DefaultModelPath().c_str(), nullptr, error, sizeof error);
  ASSERT_NE(bare, nullptr) << error;
  mjData* d = mj_makeData(bare);
  for (int i = 0; i < bare->na; ++i) d->act[i] = 1e6;
  d->qvel[0] = 0.1;
  d->qfrc_passive[0] = 1.5;
  mjcb_passive(bare, d);
  EXPECT_EQ(d->qfrc_passive[0], 1.5);
  for (int i = 0; i < bare->na; ++i) EXPECT_EQ(d->act_dot[i], 0.0);
  for (int k = 0; k < 100; ++k) mj_step(bare, d);
  for (int i = 0; i < bare->na; ++i) EXPECT_EQ(d->act[i], 1e6);
  EXPECT_TRUE(std::isfinite(d->qpos[0]));
  mj_deleteData(d);
  mj_deleteModel(bare);
}

// The plant's own input checks: a non-finite command is refused, the state left as it was.
TEST(Numerics, NonFiniteCommandsAreRefused) {
  const auto plant = Plant::FromFile(DefaultModelPath());
  plant->AdvanceVoltage(1.0, kPeriod);
  const PlantState before = plant->Truth();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {nan, inf, -inf}) {
    EXPECT_THROW(plant->AdvanceVoltage(bad, kPeriod), InputError);
    EXPECT_THROW(plant->AdvanceLoadPressure(bad, kPeriod), InputError);
  }
  EXPECT_THROW(plant->AdvanceVoltage(1.0, 0.5 * plant->timestep()), InputError);
  try {
    plant->AdvanceVoltage(nan, kPeriod);
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "plant: valve voltage u must be finite (got nan)");
  }
  const PlantState after = plant->Truth();
  EXPECT_EQ(std::memcmp(&before, &after, sizeof before), 0);
}

// A plant too stiff for its step diverges: RuntimeFault naming the time, and the plant is left in
// its last finite state (MuJoCo 2.2.2 would otherwise have reset it silently).
TEST(Numerics, DivergenceIsAFaultThatKeepsTheLastFiniteState) {
  const TempDir dir;
  const auto plant = PlantFromText(dir, WithNumeric(DefaultModelText(), "bulk_modulus", "7e14"));
  try {
    plant->AdvanceVoltage(2.0, 0.5);
    FAIL() << "a bulk modulus 1e6 times too stiff for the step must diverge";
  } catch (const RuntimeFault& e) {
    char when[64];
    std::snprintf(when, sizeof when, "last finite state at t=%.9g s", plant->time());
    EXPECT_NE(std::string(e.what()).find(when), std::string::npos) << e.what();
  }
  const PlantState s = plant->Truth();
  EXPECT_GT(s.t, 0.0);
  EXPECT_LT(s.t, 0.5);
  for (double x : {s.y, s.v, s.z, s.x_v, s.w_v, s.p_a, s.p_b}) EXPECT_TRUE(std::isfinite(x));
}

// Sensor noise: off by default (the truth exactly), seeded (the same seed repeats, another one
// does not), quantised to whole quanta, and about the deviation asked for.
TEST(Numerics, SensorNoiseIsSeededAndQuantised) {
  const auto plant = Plant::FromFile(DefaultModelPath());
  plant->AdvanceVoltage(1.0, kPeriod);
  const SensorSample exact = plant->Sense();
  EXPECT_EQ(exact.y, plant->Truth().y);
  EXPECT_EQ(exact.p_a, plant->Truth().p_a);

  SensorNoise noise;
  noise.position_std = 1e-6;
  noise.pressure_std = 1e4;
  noise.pressure_quantum = 100;
  const auto samples = [&](unsigned seed) {
    noise.seed = seed;
    plant->SetSensorNoise(noise);
    std::vector<SensorSample> out(2000);
    for (SensorSample& s : out) s = plant->Sense();
    return out;
  };
  const auto a = samples(7), b = samples(7), c = samples(8);
  double sum = 0, sum_squares = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].y, b[k].y);
    EXPECT_EQ(a[k].p_a, b[k].p_a);
    EXPECT_EQ(std::fmod(a[k].p_a, 100.0), 0.0);
    EXPECT_EQ(a[k].v, exact.v);
    const double e = a[k].y - exact.y;
    sum += e;
    sum_squares += e * e;
  }
  EXPECT_NE(a[0].y, c[0].y);
  const double n = static_cast<double>(a.size());
  EXPECT_NEAR(sum / n, 0.0, 1e-7);                        // 4 sigma of the mean
  EXPECT_NEAR(std::sqrt(sum_squares / n), 1e-6, 0.1e-6);  // 6 sigma of the deviation
  noise.pressure_std = -1;
  EXPECT_THROW(plant->SetSensorNoise(noise), InputError);
}

}  // namespace
}  // namespace nhms::test
