// Cost of one control update of each controller and of one step of the trajectory
// initialisation, on the inputs the paper scenario gives them: each controller's own in-process
// run is recorded once (sensor samples and filtered references), then replayed update by update,
// the controller reset at the end of the 12 s run as a new run would.
//   ControllerUpdate/<name>  Controller::Update, one control period (the controller's own)
//   BesselStep               BesselTrajectory::Step and output(): 12th-order filter, one period

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "nhms/nodes/control_node.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/control/scenario.h"
#include "nhms/control/trajectory.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/plant/plant.h"

namespace {

const nhms::ControllerConfig& Config() {
  static const nhms::ControllerConfig config =
      nhms::LoadControllerConfig(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
  return config;
}

// The samples of `controller`'s run of the paper scenario, in process.
std::vector<nhms::TraceSample> RecordedRun(const std::string& controller) {
  const auto plant = nhms::Plant::FromFile(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml");
  const auto node = nhms::MakeControlNode(controller, "paper", Config());
  nhms::ClosedLoopOptions options;
  options.duration_s = node->scenario().duration();
  return nhms::RunClosedLoop(*plant, *node, options).samples;
}

void ControllerUpdate(benchmark::State& state, const std::string& name) {
  const std::vector<nhms::TraceSample> run = RecordedRun(name);
  const auto controller = nhms::MakeController(name, Config());
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == run.size()) {
      k = 0;
      controller->Reset();
    }
    const nhms::TraceSample& sample = run[k++];
    benchmark::DoNotOptimize(controller->Update(sample.sensor, sample.controller.reference));
  }
}

void BesselStep(benchmark::State& state) {
  const nhms::ControllerConfig& config = Config();
  nhms::BesselTrajectory trajectory(config.bessel_cutoff, config.period);
  const auto scenario = nhms::MakeScenario("paper", {});
  std::vector<double> raw;  // r(t_k) of the whole run, so that only the filter is timed
  for (double t = 0; t < scenario->duration(); t += config.period) {
    raw.push_back(scenario->RawReference(t));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == raw.size()) {
      k = 0;
      trajectory.Reset();
    }
    benchmark::DoNotOptimize(trajectory.output());
    trajectory.Step(raw[k++]);
  }
}

}  // namespace

BENCHMARK_CAPTURE(ControllerUpdate, casc-lugre, std::string("casc-lugre"));
BENCHMARK_CAPTURE(ControllerUpdate, casc, std::string("casc"));
BENCHMARK_CAPTURE(ControllerUpdate, pi, std::string("pi"));
BENCHMARK_CAPTURE(ControllerUpdate, bs2, std::string("bs2"));
BENCHMARK_CAPTURE(ControllerUpdate, casc-ff, std::string("casc-ff"));
BENCHMARK(BesselStep);

BENCHMARK_MAIN();
