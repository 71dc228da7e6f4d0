#include "nhms/sweep/sweep_plan.h"

#include <filesystem>

#include "nhms/nodes/control_node.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/controller_factory.h"
#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/plant/plant.h"
#include "nhms/sweep/sweep_cases.h"

namespace nhms {
namespace {

// Runs `check`; its InputError comes out prefixed with the spec and what was checked.
template <typename Check>
void Checked(const SweepSpec& spec, const std::string& what, Check check) {
  try {
    check();
  } catch (const InputError& e) {
    throw InputError(spec.source + ": " + what + ": " + e.what());
  }
}

}  // namespace

std::vector<SweepRun> PlanRuns(const SweepSpec& spec, double duration_s) {
  const double duration = duration_s > 0 ? duration_s : spec.duration_s;
  for (const std::string& controller : spec.controllers) {
    Checked(spec, "controllers", [&] { RequireControllerName(controller); });
  }
  const ControllerConfig config_read = LoadControllerConfig(spec.controller_config_path);
  for (const std::string& scenario : spec.scenarios) {
    Checked(spec, "scenarios", [&] {
      if (MakeScenario(scenario, ScenarioLimitsOf(config_read))->duration() <= 0 &&
          duration <= 0) {
        throw InputError("scenario " + scenario + " is open-ended: give a duration");
      }
    });
  }
  const std::string model = std::filesystem::absolute(spec.model_path).string();
  const std::string config = std::filesystem::absolute(spec.controller_config_path).string();
  const std::vector<std::string> reported = ReportedParameters(spec);
  std::vector<SweepRun> runs;
  for (const PlantCase& c : ExpandCases(spec)) {
    Checked(spec, "case '" + c.name + "'", [&] { Plant::FromFile(model, c.overrides); });
    for (const std::string& controller : spec.controllers) {
      for (const std::string& scenario : spec.scenarios) {
        runs.push_back({c.name, c.overrides, reported, controller, scenario, duration, model, config});
      }
    }
  }
  return runs;
}

}  // namespace nhms
