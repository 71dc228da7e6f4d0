// Cost of one control update of each controller and of one step of the trajectory
// initialisation, on the inputs the paper scenario gives them: each controller's own in-process
// run is recorded once (sensor samples and filtered references), then replayed update by update,
// the controller reset at the end of the 12 s run as a new run would.
//   ControllerUpdate/<name>  Controller::Update, one control period (the controller's own)
//   BesselStep               BesselTrajectory::Step and output(): 12th-order filter, one period

#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/control/reference_source.h"
#include "nhms/control/scenario.h"
#include "nhms/control/trajectory.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/nodes/control_node.h"
#include "nhms/plant/plant.h"

namespace {

const nhms::ControllerConfig& Config() {
  static const nhms::ControllerConfig config =
      nhms::LoadControllerConfig(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
  return config;
}

// One update's inputs: the sensor sample and the whole reference (every derivative the
// trajectory gives; the trace's controller state keeps only y, dy and ddy, which casc-ff's
// feed-forward would see as a reference without its third derivative).
struct UpdateInputs {
  nhms::SensorSample sensor;
  nhms::Reference reference;
};

// The inputs of `controller`'s run of the paper scenario, in process: its sensor samples, and the
// references the node gave it, regenerated as ControlNode does (current, then advance).
std::vector<UpdateInputs> RecordedRun(const std::string& controller) {
  const auto plant = nhms::Plant::FromFile(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml");
  const auto node = nhms::MakeControlNode(controller, nhms::kPaperScenario, Config());
  nhms::ClosedLoopOptions options;
  options.duration_s = node->scenario().duration();
  const nhms::RunTrace trace = nhms::RunClosedLoop(*plant, *node, options);
  nhms::ReferenceSource references(
      nhms::MakeScenario(nhms::kPaperScenario, nhms::ScenarioLimitsOf(Config())), node->period(),
      Config().bessel_cutoff);
  std::vector<UpdateInputs> run;
  for (const nhms::TraceSample& sample : trace.samples) {
    run.push_back({sample.sensor, references.current()});
    references.Advance(sample.sensor.t);
  }
  return run;
}

void ControllerUpdate(benchmark::State& state, const std::string& name) {
  const std::vector<UpdateInputs> run = RecordedRun(name);
  const auto controller = nhms::MakeController(name, Config());
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == run.size()) {
      k = 0;
      controller->Reset();
    }
    const UpdateInputs& inputs = run[k++];
    benchmark::DoNotOptimize(controller->Update(inputs.sensor, inputs.reference));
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

// The names are tokens: formatted, "casc-lugre" would become the benchmark "casc - lugre".
// clang-format off
BENCHMARK_CAPTURE(ControllerUpdate, casc-lugre, std::string("casc-lugre"));
BENCHMARK_CAPTURE(ControllerUpdate, casc, std::string("casc"));
BENCHMARK_CAPTURE(ControllerUpdate, pi, std::string("pi"));
BENCHMARK_CAPTURE(ControllerUpdate, bs2, std::string("bs2"));
BENCHMARK_CAPTURE(ControllerUpdate, casc-ff, std::string("casc-ff"));
// clang-format on
BENCHMARK(BesselStep);

BENCHMARK_MAIN();
