#include "nhms/sweep/sweep_cases.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

std::string Joined(const PlantOverrides& overrides) {
  std::string name;
  for (const ParameterOverride& o : overrides) name += (name.empty() ? "" : ", ") + Describe(o);
  return name;
}

// The swept part of each case: grid points, random draws, or one empty variation.
std::vector<PlantOverrides> SweptVariations(const SweepSpec& spec) {
  std::vector<PlantOverrides> variations;
  if (!spec.grid.empty()) {
    std::vector<std::size_t> index(spec.grid.size(), 0);
    while (true) {
      PlantOverrides point;
      for (std::size_t a = 0; a < spec.grid.size(); ++a) {
        point.push_back({spec.grid[a].name, spec.grid[a].kind, spec.grid[a].amounts[index[a]]});
      }
      variations.push_back(point);
      std::size_t a = spec.grid.size();  // odometer, the last axis fastest
      while (a > 0 && ++index[a - 1] == spec.grid[a - 1].amounts.size()) index[--a] = 0;
      if (a == 0) break;
    }
  } else if (spec.random.count > 0) {
    // mt19937_64 is specified bit for bit, and 53 of its bits make the uniform variate here
    // (std::uniform_real_distribution is not portable), so a seed gives the same draws anywhere.
    std::mt19937_64 rng(spec.random.seed);
    for (int k = 0; k < spec.random.count; ++k) {
      PlantOverrides draw;
      for (const BoxSide& side : spec.random.box) {
        const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
        draw.push_back({side.name, side.kind, side.lo + unit * (side.hi - side.lo)});
      }
      variations.push_back(draw);
    }
  } else {
    variations.emplace_back();
  }
  return variations;
}

std::string VariationName(const SweepSpec& spec, const PlantOverrides& variation, std::size_t k) {
  if (spec.random.count > 0) return "random " + std::to_string(k + 1);
  return Joined(variation);
}

}  // namespace

std::vector<PlantCase> ExpandCases(const SweepSpec& spec) {
  const std::vector<NamedCase> named =
      spec.cases.empty() ? std::vector<NamedCase>{{"nominal", {}}} : spec.cases;
  const std::vector<PlantOverrides> variations = SweptVariations(spec);
  std::vector<PlantCase> cases;
  for (const NamedCase& c : named) {
    for (std::size_t k = 0; k < variations.size(); ++k) {
      PlantCase out{c.name, c.overrides};
      for (const ParameterOverride& o : variations[k]) {
        const auto same = [&](const ParameterOverride& x) { return x.name == o.name; };
        if (std::any_of(c.overrides.begin(), c.overrides.end(), same)) {
          throw InputError(spec.source + ": case '" + c.name + "' sets '" + o.name +
                           "', which the " + (spec.grid.empty() ? "random box" : "grid") +
                           " sweeps too");
        }
        out.overrides.push_back(o);
      }
      const std::string swept = VariationName(spec, variations[k], k);
      if (!swept.empty()) out.name = spec.cases.empty() ? swept : c.name + ": " + swept;
      cases.push_back(std::move(out));
    }
  }
  return cases;
}

std::vector<std::string> ReportedParameters(const SweepSpec& spec) {
  std::vector<std::string> names;
  const auto add = [&](const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  for (const GridAxis& axis : spec.grid) add(axis.name);
  for (const BoxSide& side : spec.random.box) add(side.name);
  for (const NamedCase& c : spec.cases) {
    for (const ParameterOverride& o : c.overrides) add(o.name);
  }
  return names;
}

}  // namespace nhms
