// Cost of one plant step (one MuJoCo RK4 step of the model's timestep) with the hydraulic and
// LuGre plugins, beside bare mj_step on the same MJCF with the plugins removed, in one run:
//   BareStep          models/nhms.xml without its <actuator> section: the load alone, same options
//   UnroutedActuators the full model loaded by plain mj_loadXML: the state actuators'
//                     transmission and the larger RK4 state, but no plugin registered for that
//                     model
//   PluginStep        mj_step on a Plant's registered model: the plugins compute every stage
//   PlantAdvance      Plant::AdvanceVoltage, one 5 ms control period per call, with its
//                     finite-state checks
// All drive the valve with 2 V at 5 Hz, the voltage changed every 5 ms as a 200 Hz controller
// would, and restart every simulated second so the load stays inside its stroke.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "nhms/plant/plant.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriod = 0.005;  // s, 200 Hz
constexpr double kRun = 1.0;       // s between restarts

std::string ModelPath() { return std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml"; }

long long StepsIn(double duration, double timestep) { return std::llround(duration / timestep); }

// The voltage of the period that step `step` (counted from a restart) lies in.
double Voltage(long long step, double timestep) {
  const long long per_period = StepsIn(kPeriod, timestep);
  const double t = static_cast<double>(step / per_period * per_period) * timestep;
  return 2.0 * std::sin(2 * kPi * 5 * t);
}

mjModel* Load(const std::string& path) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (m == nullptr) throw std::runtime_error(path + ": " + error);
  return m;
}

// The MJCF with the plugins removed: no actuators, hence no states or forces of theirs.
mjModel* LoadBare() {
  std::ifstream in(ModelPath());
  std::ostringstream text;
  text << in.rdbuf();
  const std::string bare =
      std::regex_replace(text.str(), std::regex("<actuator>[^]*</actuator>"), "");
  char path[] = "/tmp/nhms_bench_bare_XXXXXX.xml";
  const int fd = mkstemps(path, 4);
  if (fd < 0) throw std::runtime_error("mkstemps failed");
  std::ofstream(path) << bare;
  mjModel* m = Load(path);
  std::remove(path);
  if (m->nu != 0) throw std::runtime_error("bare model still has actuators");
  return m;
}

// Steps (m, d) with the valve voltage on actuator `valve` (-1: none), per step.
void RunSteps(benchmark::State& state, const mjModel* m, mjData* d, int valve,
              const mjData* initial) {
  const double h = m->opt.timestep;
  const long long per_run = StepsIn(kRun, h);
  long long step = 0;
  for (auto _ : state) {
    if (step % per_run == 0) mj_copyData(d, m, initial);
    if (valve >= 0) d->ctrl[valve] = Voltage(step % per_run, h);
    mj_step(m, d);
    ++step;
  }
  benchmark::DoNotOptimize(d->qpos[0]);
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(step) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BareStep(benchmark::State& state) {
  mjModel* m = LoadBare();
  mjData* d = mj_makeData(m);
  mjData* initial = mj_makeData(m);
  RunSteps(state, m, d, -1, initial);
  mj_deleteData(initial);
  mj_deleteData(d);
  mj_deleteModel(m);
}

void UnroutedActuators(benchmark::State& state) {
  mjModel* m = Load(ModelPath());
  mjData* d = mj_makeData(m);
  mjData* initial = mj_makeData(m);
  RunSteps(state, m, d, mj_name2id(m, mjOBJ_ACTUATOR, "spool_position"), initial);
  mj_deleteData(initial);
  mj_deleteData(d);
  mj_deleteModel(m);
}

void PluginStep(benchmark::State& state) {
  const auto plant = nhms::Plant::FromFile(ModelPath());
  const mjModel* m = plant->model();
  mjData* d = mj_makeData(m);
  RunSteps(state, m, d, mj_name2id(m, mjOBJ_ACTUATOR, "spool_position"), plant->data());
  mj_deleteData(d);
}

void PlantAdvance(benchmark::State& state) {
  const auto plant = nhms::Plant::FromFile(ModelPath());
  const double h = plant->timestep();
  const long long per_period = StepsIn(kPeriod, h), per_run = StepsIn(kRun, h);
  long long step = 0;
  for (auto _ : state) {
    if (step % per_run == 0) plant->Reset();
    plant->AdvanceVoltage(Voltage(step % per_run, h), kPeriod);
    step += per_period;
  }
  benchmark::DoNotOptimize(plant->Truth().y);
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(step) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BareStep);
BENCHMARK(UnroutedActuators);
BENCHMARK(PluginStep);
BENCHMARK(PlantAdvance);

BENCHMARK_MAIN();
