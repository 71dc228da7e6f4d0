#include "nhms/control/config_section.h"

#include <cmath>
#include <sstream>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"

namespace nhms {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? " (line " + std::to_string(mark.line + 1) + ")" : "";
}

}  // namespace

ConfigSection::ConfigSection(const YAML::Node& node, std::string path, std::string source)
    : node_(node), path_(std::move(path)), source_(std::move(source)) {
  if (!node_.IsMap()) {
    Fail(path_.empty() ? "the top level" : "key '" + path_ + "'", "must be a mapping", node_);
  }
  std::set<std::string> keys;
  for (const auto& item : node_) {
    if (!item.first.IsScalar()) {
      Fail(path_.empty() ? "the top level" : "key '" + path_ + "'",
           "has a key that is not a scalar", item.first);
    }
    const std::string key = item.first.Scalar();
    if (!keys.insert(key).second) Fail("key '" + Path(key) + "'", "appears twice", item.first);
  }
}

void ConfigSection::Finish() const {
  for (const auto& item : node_) {
    const std::string key = item.first.Scalar();
    if (!read_.count(key)) {
      Fail("key '" + Path(key) + "'", "is not a known key" + Expected(), item.first);
    }
  }
}

ConfigSection ConfigSection::Map(const std::string& key) {
  return ConfigSection(Get(key), Path(key), source_);
}

bool ConfigSection::Has(const std::string& key) {
  asked_.push_back(key);
  if (!node_[key].IsDefined()) return false;
  read_.insert(key);
  return true;
}

double ConfigSection::Number(const std::string& key, double lo, bool lo_inclusive, double hi) {
  return CheckNumber(Get(key), Path(key), lo, lo_inclusive, hi);
}

std::array<double, 2> ConfigSection::Pair(const std::string& key, double lo, bool lo_inclusive) {
  const YAML::Node node = Get(key);
  if (!node.IsSequence() || node.size() != 2) {
    Fail("key '" + Path(key) + "'", "must be a list of 2 numbers", node);
  }
  return {CheckNumber(node[0], Path(key) + "[0]", lo, lo_inclusive, kInf),
          CheckNumber(node[1], Path(key) + "[1]", lo, lo_inclusive, kInf)};
}

std::array<double, 2> ConfigSection::IncreasingPair(const std::string& key, double lo,
                                                    bool lo_inclusive) {
  const std::array<double, 2> pair = Pair(key, lo, lo_inclusive);
  if (!(pair[0] < pair[1])) {
    Fail("key '" + Path(key) + "'", "must be [low, high] with low < high", node_[key]);
  }
  return pair;
}

std::array<double, 2> ConfigSection::FactorBox(const std::string& key) {
  const std::array<double, 2> f = Pair(key, 0, kExclusive);
  if (!(f[0] <= 1.0 && 1.0 <= f[1])) {
    Fail("key '" + Path(key) + "'", "must be [lower, upper] with lower <= 1 <= upper", node_[key]);
  }
  return f;
}

void ConfigSection::Fail(const std::string& what, const std::string& problem,
                         const YAML::Node& at) const {
  throw InputError(Printable(source_ + ": " + what + " " + problem + LineOf(at)));
}

std::string ConfigSection::Path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string ConfigSection::Expected() const {
  std::string list;
  for (const std::string& k : asked_) list += (list.empty() ? "" : ", ") + k;
  return " (expected: " + list + ")";
}

YAML::Node ConfigSection::Get(const std::string& key) {
  read_.insert(key);
  asked_.push_back(key);
  const YAML::Node child = node_[key];
  if (!child.IsDefined()) Fail("key '" + Path(key) + "'", "is missing", node_);
  return child;
}

double ConfigSection::CheckNumber(const YAML::Node& node, const std::string& path, double lo,
                                  bool lo_inclusive, double hi) const {
  double x = 0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, x)) {
    const std::string got = node.IsScalar() ? " (got '" + node.Scalar() + "')" : "";
    Fail("key '" + path + "'", "must be a number" + got, node);
  }
  std::ostringstream got;
  got << " (got " << x << ")";
  if (!std::isfinite(x)) Fail("key '" + path + "'", "must be finite" + got.str(), node);
  const bool above = lo_inclusive ? x >= lo : x > lo;
  if (!above || x > hi) {
    std::ostringstream range;
    range << "must be " << (lo_inclusive ? ">= " : "> ") << lo;
    if (std::isfinite(hi)) range << " and <= " << hi;
    Fail("key '" + path + "'", range.str() + got.str(), node);
  }
  return x;
}

}  // namespace nhms
