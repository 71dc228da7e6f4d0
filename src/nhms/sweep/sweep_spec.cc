#include "nhms/sweep/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "nhms/control/controller_config.h"
#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/core/input_file.h"
#include "nhms/core/message_text.h"
#include "nhms/core/project_files.h"

namespace nhms {
namespace {

// Reads YAML nodes of one file, every problem one InputError line: "FILE: key 'a.b' PROBLEM
// (line N)".
class SpecReader {
 public:
  explicit SpecReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& problem,
                         const YAML::Node& at) const {
    const YAML::Mark mark = at.Mark();
    const std::string line = mark.line >= 0 ? " (line " + std::to_string(mark.line + 1) + ")" : "";
    const std::string what = path.empty() ? "the top level" : "key '" + path + "'";
    throw InputError(Printable(source_ + ": " + what + " " + problem + line));
  }

  // The keys of a mapping, each once and each one of `allowed`.
  void RequireMap(const YAML::Node& node, const std::string& path,
                  const std::set<std::string>& allowed) const {
    if (!node.IsMap()) Fail(path, "must be a mapping", node);
    std::set<std::string> seen;
    for (const auto& item : node) {
      if (!item.first.IsScalar()) Fail(path, "has a key that is not a scalar", item.first);
      const std::string key = item.first.Scalar();
      if (!seen.insert(key).second) Fail(Join(path, key), "appears twice", item.first);
      if (!allowed.empty() && !allowed.count(key)) {
        std::string list;
        for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
        Fail(Join(path, key), "is not a known key (expected: " + list + ")", item.first);
      }
    }
  }

  double Number(const YAML::Node& node, const std::string& path) const {
    double x = 0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, x)) {
      Fail(path, "must be a number" + Got(node), node);
    }
    if (!std::isfinite(x)) Fail(path, "must be finite" + Got(node), node);
    return x;
  }

  // A whole number in [lo, hi].
  long long Whole(const YAML::Node& node, const std::string& path, long long lo,
                  long long hi) const {
    const double x = Number(node, path);
    if (x != std::floor(x) || x < static_cast<double>(lo) || x > static_cast<double>(hi)) {
      Fail(path,
           "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" +
               Got(node),
           node);
    }
    return static_cast<long long>(x);
  }

  std::string String(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar() || node.Scalar().empty()) Fail(path, "must be a non-empty string", node);
    return node.Scalar();
  }

  std::vector<std::string> Strings(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence() || node.size() == 0) Fail(path, "must be a non-empty list", node);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < node.size(); ++i) out.push_back(String(node[i], Index(path, i)));
    return out;
  }

  std::vector<double> Numbers(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence() || node.size() == 0) {
      Fail(path, "must be a non-empty list of numbers", node);
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < node.size(); ++i) out.push_back(Number(node[i], Index(path, i)));
    return out;
  }

  // {factor: X} or {value: X} (X read by `read`): the kind and X.
  template <typename Read>
  auto Amount(const YAML::Node& node, const std::string& path, Read read) const {
    RequireMap(node, path, {"factor", "value"});
    if (node.size() != 1) Fail(path, "must hold exactly one of factor, value", node);
    const std::string kind = node.begin()->first.Scalar();
    return std::make_pair(
        kind == "factor" ? ParameterOverride::Kind::kFactor : ParameterOverride::Kind::kValue,
        read(node.begin()->second, Join(path, kind)));
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string Index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

 private:
  static std::string Got(const YAML::Node& node) {
    return node.IsScalar() ? " (got '" + node.Scalar() + "')" : "";
  }
  std::string source_;
};

// A path in the spec: absolute as written, else a project file as the other programs find them.
std::string Resolve(const std::string& path) {
  return std::filesystem::path(path).is_absolute() ? path : ProjectFile(path);
}

PlantOverrides ReadOverrides(const SpecReader& r, const YAML::Node& node, const std::string& path) {
  r.RequireMap(node, path, {});
  PlantOverrides overrides;
  for (const auto& item : node) {
    const std::string name = item.first.Scalar();
    const std::string at = SpecReader::Join(path, name);
    const auto [kind, amount] = r.Amount(
        item.second, at, [&](const YAML::Node& n, const std::string& p) { return r.Number(n, p); });
    overrides.push_back({name, kind, amount});
  }
  return overrides;
}

std::vector<NamedCase> ReadCases(const SpecReader& r, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) r.Fail("cases", "must be a non-empty list", node);
  std::vector<NamedCase> cases;
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string path = SpecReader::Index("cases", i);
    r.RequireMap(node[i], path, {"name", "set"});
    if (!node[i]["name"]) r.Fail(SpecReader::Join(path, "name"), "is missing", node[i]);
    NamedCase c;
    c.name = r.String(node[i]["name"], SpecReader::Join(path, "name"));
    if (!names.insert(c.name).second) {
      r.Fail(SpecReader::Join(path, "name"), "repeats case '" + c.name + "'", node[i]["name"]);
    }
    if (node[i]["set"])
      c.overrides = ReadOverrides(r, node[i]["set"], SpecReader::Join(path, "set"));
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<GridAxis> ReadGrid(const SpecReader& r, const YAML::Node& node) {
  r.RequireMap(node, "grid", {});
  if (node.size() == 0) r.Fail("grid", "must name at least one parameter", node);
  std::vector<GridAxis> grid;
  for (const auto& item : node) {
    GridAxis axis;
    axis.name = item.first.Scalar();
    std::tie(axis.kind, axis.amounts) =
        r.Amount(item.second, SpecReader::Join("grid", axis.name),
                 [&](const YAML::Node& n, const std::string& p) { return r.Numbers(n, p); });
    grid.push_back(std::move(axis));
  }
  return grid;
}

RandomDraws ReadRandom(const SpecReader& r, const YAML::Node& node) {
  r.RequireMap(node, "random", {"count", "seed", "box"});
  for (const char* key : {"count", "seed", "box"}) {
    if (!node[key]) r.Fail(std::string("random.") + key, "is missing", node);
  }
  RandomDraws draws;
  draws.count = static_cast<int>(r.Whole(node["count"], "random.count", 1, kMaxSweepRuns));
  draws.seed = static_cast<std::uint64_t>(r.Whole(node["seed"], "random.seed", 0, 1LL << 53));
  r.RequireMap(node["box"], "random.box", {});
  if (node["box"].size() == 0) r.Fail("random.box", "must name at least one parameter", node);
  for (const auto& item : node["box"]) {
    BoxSide side;
    side.name = item.first.Scalar();
    const std::string path = SpecReader::Join("random.box", side.name);
    std::vector<double> bounds;
    std::tie(side.kind, bounds) =
        r.Amount(item.second, path,
                 [&](const YAML::Node& n, const std::string& p) { return r.Numbers(n, p); });
    if (bounds.size() != 2 || !(bounds[0] <= bounds[1])) {
      r.Fail(path, "must be [lo, hi] with lo <= hi", item.second);
    }
    side.lo = bounds[0];
    side.hi = bounds[1];
    draws.box.push_back(side);
  }
  return draws;
}

}  // namespace

SweepSpec ParseSweepSpec(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = [&] {
    try {
      return YAML::Load(yaml_text);
    } catch (const YAML::Exception& e) {
      throw InputError(Printable(source + ": " + e.what()));
    }
  }();
  const SpecReader r(source);
  r.RequireMap(root, "",
               {"model", "controller_config", "controllers", "scenarios", "duration", "cases",
                "grid", "random"});
  SweepSpec spec;
  spec.source = source;
  spec.model_path = Resolve(root["model"] ? r.String(root["model"], "model") : "models/nhms.xml");
  spec.controller_config_path =
      root["controller_config"] ? Resolve(r.String(root["controller_config"], "controller_config"))
                                : DefaultControllerConfigPath();
  if (!root["controllers"]) r.Fail("controllers", "is missing", root);
  spec.controllers = r.Strings(root["controllers"], "controllers");
  spec.scenarios = root["scenarios"] ? r.Strings(root["scenarios"], "scenarios")
                                     : std::vector<std::string>{kPaperScenario};
  if (root["duration"]) {
    spec.duration_s = r.Number(root["duration"], "duration");
    if (spec.duration_s <= 0) r.Fail("duration", "must be > 0", root["duration"]);
  }
  if (root["cases"]) spec.cases = ReadCases(r, root["cases"]);
  if (root["grid"]) spec.grid = ReadGrid(r, root["grid"]);
  if (root["random"]) {
    if (root["grid"])
      r.Fail("random", "cannot be combined with grid (one or the other)", root["random"]);
    spec.random = ReadRandom(r, root["random"]);
  }
  // The runs are planned before any starts: bounded like random.count, not by the memory a
  // 100^5 grid would take.
  double points = spec.random.count > 0 ? spec.random.count : 1;
  for (const GridAxis& axis : spec.grid) points *= static_cast<double>(axis.amounts.size());
  const double runs = points * static_cast<double>(std::max<std::size_t>(1, spec.cases.size()) *
                                                   spec.controllers.size() * spec.scenarios.size());
  if (runs > kMaxSweepRuns) {
    throw InputError(source + ": the sweep has " + FormatNumber(runs, 6) +
                     " runs (cases x grid points or draws x controllers x scenarios), more than "
                     "the limit of " +
                     std::to_string(kMaxSweepRuns));
  }
  return spec;
}

SweepSpec LoadSweepSpec(const std::string& path) {
  return ParseSweepSpec(ReadBoundedFile(path, "sweep spec (YAML)", kMaxYamlBytes), path);
}

}  // namespace nhms
