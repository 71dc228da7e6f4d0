#pragma once
// One mapping of a controller config (YAML), read strictly: every key asked for must be there,
// every key there must have been asked for (Finish), numbers finite and in range. Any problem is
// one InputError line naming the file, the key's dotted path and its line. The built-in
// controllers' sections are read with it, and so is the section of a controller added from
// outside (ControllerConfig::Section).

#include <array>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace nhms {

class ConfigSection {
 public:
  static constexpr bool kInclusive = true, kExclusive = false;

  // `path`: the dotted key of this mapping ("" for the top level); `source` names the file.
  ConfigSection(const YAML::Node& node, std::string path, std::string source);

  // Call after the last read: every key present must have been read.
  void Finish() const;

  const YAML::Node& Node() const { return node_; }
  ConfigSection Map(const std::string& key);
  // Whether an optional key is there; either way it counts as known for Finish.
  bool Has(const std::string& key);

  // A finite number with lo < x (or lo <= x with lo_inclusive), and x <= hi.
  double Number(const std::string& key, double lo, bool lo_inclusive,
                double hi = std::numeric_limits<double>::infinity());
  std::array<double, 2> Pair(const std::string& key, double lo, bool lo_inclusive);
  // A pair as above whose first number is below its second.
  std::array<double, 2> IncreasingPair(const std::string& key, double lo, bool lo_inclusive);
  // [lower, upper] factors of a prior, 0 < lower <= 1 <= upper.
  std::array<double, 2> FactorBox(const std::string& key);

  // Throws the InputError line: "<source>: <what> <problem> (line N)".
  [[noreturn]] void Fail(const std::string& what, const std::string& problem,
                         const YAML::Node& at) const;

 private:
  std::string Path(const std::string& key) const;
  std::string Expected() const;
  YAML::Node Get(const std::string& key);
  double CheckNumber(const YAML::Node& node, const std::string& path, double lo, bool lo_inclusive,
                     double hi) const;

  YAML::Node node_;
  std::string path_;
  std::string source_;
  std::set<std::string> read_;
  std::vector<std::string> asked_;
};

}  // namespace nhms
