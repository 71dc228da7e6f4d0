#include "nhms/sweep/sweep_run.h"

#include <limits>

#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/figures/run_summary.h"
#include "nhms/nodes/control_node.h"
#include "nhms/plant/plant.h"

namespace nhms {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

const char* KindName(ParameterOverride::Kind kind) {
  return kind == ParameterOverride::Kind::kFactor ? "factor" : "value";
}

}  // namespace

SweepRow RunSweepRun(const SweepRun& run, const ControllerConfig& config) {
  const auto plant = Plant::FromFile(run.model_path, run.overrides);
  const auto node = MakeControlNode(run.controller, run.scenario, config);
  SweepRow row;
  row.case_name = run.case_name;
  for (const std::string& name : run.reported) {
    row.parameters.emplace_back(name, ModelParameter(plant->model(), name, run.model_path));
  }
  row.controller = run.controller;
  row.scenario = run.scenario;

  ClosedLoopOptions loop;
  loop.duration_s = run.duration_s > 0 ? run.duration_s : node->scenario().duration();
  if (loop.duration_s <= 0) {
    throw InputError("scenario " + run.scenario + " is open-ended: give a duration");
  }
  // The same windows for every row of the scenario, a diverged run's too.
  const std::vector<TimeWindow> windows =
      DefaultWindows(node->scenario().own_windows(), TimeSpan{0.0, loop.duration_s});
  try {
    const RunSummary summary =
        Summarize(RunClosedLoop(*plant, *node, loop), plant->parameters().u_max, windows);
    for (const auto& [window, m] : summary.windows) row.windows.emplace_back(window.label, m);
    row.span = summary.span;
    row.u_max_abs = summary.u_max_abs;
    row.saturated_share = summary.saturated_share;
    row.stable = summary.stable;
    row.stability = summary.stability.reason;
  } catch (const RuntimeFault& e) {
    // A diverged plant is a result of the sweep, not the end of it: no figures.
    for (const auto& [window, m] : NotComputed(windows)) row.windows.emplace_back(window.label, m);
    row.u_max_abs = row.saturated_share = kNan;
    row.stable = false;
    row.fault = e.what();
  }
  return row;
}

nlohmann::ordered_json ToJson(const SweepRun& run) {
  nlohmann::ordered_json overrides = nlohmann::ordered_json::array();
  for (const ParameterOverride& o : run.overrides) {
    overrides.push_back({{"name", o.name}, {KindName(o.kind), o.amount}});
  }
  return {{"case", run.case_name},      {"overrides", overrides},
          {"reported", run.reported},   {"controller", run.controller},
          {"scenario", run.scenario},   {"duration", run.duration_s},
          {"model", run.model_path},    {"controller_config", run.controller_config_path},
          {"set", run.config_overrides}};
}

SweepRun SweepRunFromJson(const std::string& text, const std::string& source) {
  try {
    const auto json = nlohmann::ordered_json::parse(text);
    SweepRun run;
    run.case_name = json.at("case").get<std::string>();
    for (const auto& o : json.at("overrides")) {
      const bool factor = o.contains("factor");
      run.overrides.push_back(
          {o.at("name").get<std::string>(),
           factor ? ParameterOverride::Kind::kFactor : ParameterOverride::Kind::kValue,
           o.at(factor ? "factor" : "value").get<double>()});
    }
    run.reported = json.at("reported").get<std::vector<std::string>>();
    run.controller = json.at("controller").get<std::string>();
    run.scenario = json.at("scenario").get<std::string>();
    run.duration_s = json.at("duration").get<double>();
    run.model_path = json.at("model").get<std::string>();
    run.controller_config_path = json.at("controller_config").get<std::string>();
    if (json.contains("set")) run.config_overrides = json.at("set").get<std::vector<std::string>>();
    return run;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": not a sweep run (" + e.what() + ")");
  }
}

}  // namespace nhms
