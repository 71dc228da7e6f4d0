// The whole paper scenario (12 s simulated, casc-lugre, real inner loop) as a user runs it:
//   PaperScenario/inproc  plant and control node in this process (nhms-run --transport inproc)
//   PaperScenario/lcm     nhms-sim --mode lockstep and nhms-ctrl as two child processes over
//                         udpm on loopback (nhms-run --transport lcm), process start included
// Wall time per run; realtime_factor = simulated s per wall-clock s. The two give the same
// figures bit for bit (tests/apps/lcm_programs_test.cc): the difference is the transport.

#include <exception>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "nhms/control/controller_config.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/experiment/lcm_experiment.h"
#include "nhms/nodes/control_node.h"
#include "nhms/plant/plant.h"

namespace {

constexpr char kController[] = "casc-lugre";
constexpr char kBenchUrl[] = "udpm://239.255.76.67:7699?ttl=0";  // this benchmark's own port

const std::string kConfigPath = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";
const std::string kModelPath = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";

void SetCounters(benchmark::State& state, double simulated_s) {
  state.counters["realtime_factor"] = benchmark::Counter(
      simulated_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void InProcess(benchmark::State& state) {
  const nhms::ControllerConfig config = nhms::LoadControllerConfig(kConfigPath);
  const auto plant = nhms::Plant::FromFile(kModelPath);
  const auto node = nhms::MakeControlNode(kController, "paper", config);
  nhms::ClosedLoopOptions options;
  options.duration_s = node->scenario().duration();
  for (auto _ : state) {
    benchmark::DoNotOptimize(nhms::RunClosedLoop(*plant, *node, options).samples.data());
  }
  SetCounters(state, options.duration_s);
}

void OverLcm(benchmark::State& state) {
  const auto node =
      nhms::MakeControlNode(kController, "paper", nhms::LoadControllerConfig(kConfigPath));
  nhms::LcmExperimentOptions options;
  options.lcm_url = kBenchUrl;
  options.duration_s = node->scenario().duration();
  options.period_s = node->period();
  options.model_path = kModelPath;
  options.config_path = kConfigPath;
  options.program_dir = NHMS_BIN_DIR;
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(nhms::RunLcmExperiment(kController, options).trace.samples.data());
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  SetCounters(state, options.duration_s);
}

}  // namespace

BENCHMARK(InProcess)->Name("PaperScenario/inproc")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(OverLcm)
    ->Name("PaperScenario/lcm")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

BENCHMARK_MAIN();
