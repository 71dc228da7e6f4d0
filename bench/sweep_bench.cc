// Sweep throughput: runs per second of nhms-sweep's local engine on one thread and on every
// core, the same 4 runs each time (the paper scenario, 12 s simulated, casc-lugre and casc on
// the nominal plant and on M x2). The ratio is the speed-up the thread pool gives.
//   SweepThroughput/one_job    --jobs 1
//   SweepThroughput/all_cores  --jobs <hardware threads>

#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "nhms/control/controller_config.h"
#include "nhms/sweep/local_engine.h"
#include "nhms/sweep/sweep_plan.h"
#include "nhms/sweep/sweep_spec.h"

namespace {

constexpr char kSpec[] =
    "controllers: [casc-lugre, casc]\n"
    "cases:\n"
    "  - name: nominal\n"
    "  - name: M x2\n"
    "    set: {mass: {factor: 2}}\n";

// jobs 0: every core.
void SweepThroughput(benchmark::State& state, int jobs) {
  const nhms::ControllerConfig config =
      nhms::LoadControllerConfig(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
  const auto runs = nhms::PlanRuns(nhms::ParseSweepSpec(kSpec, "<bench>"), 0);
  const int threads = jobs > 0 ? jobs : static_cast<int>(std::thread::hardware_concurrency());
  for (auto _ : state) {
    benchmark::DoNotOptimize(nhms::RunLocally(runs, config, threads).data());
  }
  state.counters["jobs"] = threads;
  state.counters["runs_per_s"] = benchmark::Counter(
      static_cast<double>(runs.size() * state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(SweepThroughput, one_job, 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(SweepThroughput, all_cores, 0)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
