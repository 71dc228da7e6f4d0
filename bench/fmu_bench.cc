// Cost of one control period (5 ms, 20 MuJoCo steps) through the FMU's FMI 2.0 functions beside
// the plant's own step (docs/fmu.md, Cost):
//   PlantAdvance  Plant::AdvanceVoltage for one period, then Truth(): nhms's own loop
//   FmuDoStep     fmi2SetReal(u), fmi2DoStep of one period, fmi2GetReal(y, v, p_a, p_b): what an
//                 importer pays per communication step (the functions linked in, as nhms_fmu.so
//                 holds them, minus the one forwarding call of its exported names)
// Both drive the valve with 2 V at 5 Hz and restart every simulated second (the plant by Reset,
// the FMU by fmi2SetFMUstate of its state at t = 0).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <benchmark/benchmark.h>
#include <fmi2Functions.h>

#include "nhms/fmu/fmu_variables.h"
#include "nhms/fmu/model_description.h"
#include "nhms/plant/plant.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriod = 0.005;    // s, 200 Hz
constexpr int kPeriodsPerRun = 200;  // 1 s between restarts

std::string ModelPath() { return std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml"; }

double Voltage(int period) { return 2.0 * std::sin(2 * kPi * 5 * period * kPeriod); }

void Logger(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String message, ...) {
  std::fprintf(stderr, "FMU: %s\n", message);
}

void Check(fmi2Status status, const char* what) {
  if (status != fmi2OK) throw std::runtime_error(std::string(what) + " failed");
}

void PlantAdvance(benchmark::State& state) {
  const auto plant = nhms::Plant::FromFile(ModelPath());
  int period = 0;
  double y = 0;
  for (auto _ : state) {
    if (period == kPeriodsPerRun) {
      plant->Reset();
      period = 0;
    }
    plant->AdvanceVoltage(Voltage(period++), kPeriod);
    y += plant->Truth().y;
  }
  benchmark::DoNotOptimize(y);
  state.counters["ns_per_period"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void FmuDoStep(benchmark::State& state) {
  // An extracted FMU's resources/.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "nhms_bench_fmu";
  std::filesystem::create_directories(dir / "resources");
  std::filesystem::copy_file(ModelPath(), dir / "resources" / nhms::kFmuModelResource,
                             std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(ModelPath(), std::ios::binary);
  const std::string guid = nhms::FmuGuid(
      std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  const fmi2CallbackFunctions callbacks = {Logger, nullptr, nullptr, nullptr, nullptr};
  fmi2Component c = fmi2Instantiate("bench", fmi2CoSimulation, guid.c_str(),
                                    ("file://" + (dir / "resources").string()).c_str(), &callbacks,
                                    fmi2False, fmi2False);
  if (c == nullptr) throw std::runtime_error("fmi2Instantiate failed");
  Check(fmi2SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0), "fmi2SetupExperiment");
  Check(fmi2EnterInitializationMode(c), "fmi2EnterInitializationMode");
  Check(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode");
  fmi2FMUstate initial = nullptr;
  Check(fmi2GetFMUstate(c, &initial), "fmi2GetFMUstate");

  const auto variables = nhms::FmuVariables(*nhms::Plant::FromFile(ModelPath()));
  const auto reference = [&variables](const std::string& name) {
    for (const auto& v : variables) {
      if (v.name == name) return static_cast<fmi2ValueReference>(v.value_reference);
    }
    throw std::runtime_error("no variable " + name);
  };
  const fmi2ValueReference u = reference("u");
  const fmi2ValueReference outputs[] = {reference("y"), reference("v"), reference("p_a"),
                                        reference("p_b")};
  int period = 0;
  double sum = 0, values[4];
  for (auto _ : state) {
    if (period == kPeriodsPerRun) {
      Check(fmi2SetFMUstate(c, initial), "fmi2SetFMUstate");
      period = 0;
    }
    const double voltage = Voltage(period);
    Check(fmi2SetReal(c, &u, 1, &voltage), "fmi2SetReal");
    Check(fmi2DoStep(c, period * kPeriod, kPeriod, fmi2True), "fmi2DoStep");
    Check(fmi2GetReal(c, outputs, 4, values), "fmi2GetReal");
    sum += values[0];
    ++period;
  }
  benchmark::DoNotOptimize(sum);
  state.counters["ns_per_period"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  fmi2FreeFMUstate(c, &initial);
  fmi2FreeInstance(c);
  std::filesystem::remove_all(dir);
}

}  // namespace

BENCHMARK(PlantAdvance);
BENCHMARK(FmuDoStep);

BENCHMARK_MAIN();
