#pragma once
// One run of a sweep: a plant case, one controller, one scenario, in process (the closed loop of
// `nhms-run --transport inproc`), summarised by the same Summarize. A run is self-contained so
// that a worker process can do it from its JSON alone (`nhms-sweep --run-case JSON`).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "nhms/control/controller_config.h"
#include "nhms/plant/plant_overrides.h"
#include "nhms/sweep/sweep_row.h"

namespace nhms {

struct SweepRun {
  std::string case_name;
  PlantOverrides overrides;
  std::vector<std::string> reported;  // parameters whose values the row shows
  std::string controller;
  std::string scenario;
  double duration_s = 0;   // 0: the scenario's own
  std::string model_path;  // absolute, so that any worker finds it
  std::string controller_config_path;
  std::vector<std::string> config_overrides;  // nhms-sweep --set KEY=VALUE, in order
};

// Runs it. A plant that diverges gives a row with `fault` set and stable false; bad input
// (which the sweep checks before it starts) throws InputError.
SweepRow RunSweepRun(const SweepRun& run, const ControllerConfig& config);

nlohmann::ordered_json ToJson(const SweepRun& run);
// InputError naming `source` and the field if the JSON is not a run.
SweepRun SweepRunFromJson(const std::string& text, const std::string& source);

}  // namespace nhms
