#pragma once
// What `nhms-sweep SPEC.yaml` runs (docs/interfaces.md): plant variations x controllers x
// scenarios. Strict YAML: unknown keys, missing or malformed values are one InputError line naming
// the file and the key. The format, with every key but `controllers` optional:
//
//   model: models/nhms.xml              # default: the project's model
//   controller_config: config/controllers.yaml
//   controllers: [casc-lugre, casc, pi]
//   scenarios: [paper]                  # default [paper]; names as nhms-run takes them
//   duration: 12                        # s; default: each scenario's own
//   cases:                              # named plant cases; default: the nominal plant alone
//     - name: M x2
//       set: {mass: {factor: 2}, supply_pressure: {value: 70e5}}
//   grid:                               # every combination, the last parameter fastest
//     mass: {factor: [0.5, 1, 2]}
//   random:                             # or seeded draws, uniform in the box (not with grid)
//     count: 20
//     seed: 1
//     box: {bulk_modulus: {factor: [0.5, 1.5]}}
//
// Each case is combined with each grid point (or draw).

#include <cstdint>
#include <string>
#include <vector>

#include "nhms/plant/plant_overrides.h"

namespace nhms {

// The most runs a sweep may plan (random.count, and cases x grid points x controllers x
// scenarios): each run's row is kept in memory.
inline constexpr std::int64_t kMaxSweepRuns = 1000000;

struct NamedCase {
  std::string name;
  PlantOverrides overrides;
};

// One grid axis: a parameter and the factors or values it takes.
struct GridAxis {
  std::string name;
  ParameterOverride::Kind kind = ParameterOverride::Kind::kFactor;
  std::vector<double> amounts;
};

// One side of the random box: amounts drawn uniformly in [lo, hi].
struct BoxSide {
  std::string name;
  ParameterOverride::Kind kind = ParameterOverride::Kind::kFactor;
  double lo = 0, hi = 0;
};

struct RandomDraws {
  int count = 0;
  std::uint64_t seed = 1;
  std::vector<BoxSide> box;
};

struct SweepSpec {
  std::string source;      // the spec file, for messages
  std::string model_path;  // resolved (project files as the other programs find them)
  std::string controller_config_path;
  std::vector<std::string> controllers;
  std::vector<std::string> scenarios;
  double duration_s = 0;  // 0: each scenario's
  std::vector<NamedCase> cases;
  std::vector<GridAxis> grid;
  RandomDraws random;  // count 0: none
};

// Parses YAML text; `source` names it in messages.
SweepSpec ParseSweepSpec(const std::string& yaml_text, const std::string& source);

// Reads and parses a file; InputError if it cannot be read.
SweepSpec LoadSweepSpec(const std::string& path);

}  // namespace nhms
