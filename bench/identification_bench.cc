// One fit of nhms-identify (docs/identification.md, "Tests and benchmark"): the time against the
// record's length (1 parameter; 2, 4, 8, 16 s) and against the number of parameters (4 s; 1, 2,
// 3, 5), on a synthetic rig (the shipped model, five parameters changed, realistic sensors) under
// the PI with a multisine excitation. Each fit is seconds long: one iteration per case. Counters:
// the plant replays the fit ran and the solver's iterations; a replay costs in proportion to the
// record, the replays per iteration grow with the parameters (forward differences: one each).

#include <fstream>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

#include "nhms/control/controller_config.h"
#include "nhms/core/project_files.h"
#include "nhms/excitation/excitation_signal.h"
#include "nhms/excitation/excited_controller.h"
#include "nhms/excitation/multisine.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/identification/fit.h"
#include "nhms/identification/record.h"
#include "nhms/plant/plant.h"

namespace {

const std::string kModel = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";

nhms::Record RigRecord(double duration_s) {
  static std::map<double, nhms::Record> made;
  if (made.count(duration_s)) return made.at(duration_s);
  using K = nhms::ParameterOverride::Kind;
  const auto plant = nhms::Plant::FromFile(kModel, {{"flow_gain", K::kFactor, 1.15},
                                                    {"bulk_modulus", K::kFactor, 0.8},
                                                    {"f_coulomb", K::kFactor, 1.3},
                                                    {"sigma2", K::kFactor, 0.76},
                                                    {"mass", K::kFactor, 1.22},
                                                    {"sensor_position_quantum", K::kValue, 1e-6},
                                                    {"sensor_pressure_std", K::kValue, 5e3}});
  nhms::MultisineOptions signal;
  signal.duration_s = duration_s;
  signal.f_low_hz = 0.1 > 1 / duration_s ? 0.1 : 1 / duration_s;
  signal.f_high_hz = 10;
  signal.amplitude_v = 2;
  signal.crest_factor = 1.5;
  const std::string excitation = "/tmp/nhms_identification_bench_excitation.csv";
  {
    std::ofstream out(excitation);
    nhms::WriteExcitationCsv(nhms::MakeMultisine(signal).signal, "u", out);
  }
  const nhms::ControllerConfig config =
      nhms::LoadControllerConfig(nhms::DefaultControllerConfigPath());
  const auto node = nhms::MakeExcitedControlNode("pi", "setpoint", config, excitation);
  nhms::ClosedLoopOptions loop;
  loop.duration_s = duration_s;
  made.emplace(duration_s,
               nhms::RecordFromTrace(nhms::RunClosedLoop(*plant, *node, loop), "bench"));
  return made.at(duration_s);
}

void Fit(benchmark::State& state, double duration_s, int parameters) {
  const nhms::Record record = RigRecord(duration_s);
  const std::vector<std::string> all = {"flow_gain", "bulk_modulus", "mass", "f_coulomb", "sigma2"};
  nhms::FitOptions options;
  options.names.assign(all.begin(), all.begin() + parameters);
  nhms::FitResult fit;
  for (auto _ : state) fit = nhms::FitModel(kModel, record, options);
  state.counters["replays"] = fit.replays;
  state.counters["iterations"] = fit.iterations;
  state.counters["cost"] = fit.cost_fit;
}

void BM_FitVsRecordLength(benchmark::State& state) {
  Fit(state, static_cast<double>(state.range(0)), 1);
}
BENCHMARK(BM_FitVsRecordLength)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Arg(16)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_FitVsParameters(benchmark::State& state) {
  Fit(state, 4, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_FitVsParameters)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Arg(5)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
