#include "nhms/sweep/sweep_plan.h"

#include <filesystem>

#include "nhms/control/config_overrides.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/experiment/run_limits.h"
#include "nhms/nodes/control_node.h"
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

std::vector<SweepRun> PlanRuns(const SweepSpec& spec, double duration_s,
                               const std::vector<std::string>& config_overrides) {
  const double duration = duration_s > 0 ? duration_s : spec.duration_s;
  for (const std::string& controller : spec.controllers) {
    Checked(spec, "controllers", [&] { RequireControllerName(controller); });
  }
  const ControllerConfig config_read =
      LoadControllerConfig(spec.controller_config_path, config_overrides);
  if (duration > 0) {  // within what one run may take, at each controller's period
    for (const std::string& controller : spec.controllers) {
      Checked(spec, "duration", [&] {
        RequireRunDuration("duration", duration, RunPeriodOf(config_read, controller).period_s,
                           config_read.source);
      });
    }
  }
  for (const std::string& scenario : spec.scenarios) {
    Checked(spec, "scenarios", [&] {
      if (MakeScenario(scenario, ScenarioLimitsOf(config_read))->duration() <= 0 && duration <= 0) {
        throw InputError("scenario " + scenario + " is open-ended: give a duration");
      }
    });
  }
  const std::string model = std::filesystem::absolute(spec.model_path).string();
  const std::string config = std::filesystem::absolute(spec.controller_config_path).string();
  const std::vector<std::string> reported = ReportedParameters(spec);
  std::vector<SweepRun> runs;
  for (const PlantCase& c : ExpandCases(spec)) {
    // parameters(): a sweep's runs are closed loop, which refuses a model of several cylinders.
    Checked(spec, "case '" + c.name + "'",
            [&] { Plant::FromFile(model, c.overrides)->parameters(); });
    for (const std::string& controller : spec.controllers) {
      for (const std::string& scenario : spec.scenarios) {
        runs.push_back({c.name, c.overrides, reported, controller, scenario, duration, model,
                        config, config_overrides});
      }
    }
  }
  return runs;
}

}  // namespace nhms
