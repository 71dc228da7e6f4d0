#include "nhms/control/config_overrides.h"

#include <sstream>

#include "nhms/core/errors.h"
#include "nhms/core/input_file.h"
#include "nhms/core/message_text.h"

namespace nhms {
namespace {

std::vector<std::string> SplitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(key);
  while (std::getline(in, part, '.')) parts.push_back(part);
  if (!key.empty() && key.back() == '.') parts.push_back("");
  return parts;
}

std::string KeysOf(const YAML::Node& map) {
  std::string keys;
  for (const auto& item : map) keys += (keys.empty() ? "" : ", ") + item.first.Scalar();
  return keys;
}

// The value as a node of its own, without the marks of the text it came from: a message about it
// names the key and --set, not a line of the file.
YAML::Node FreshValue(const YAML::Node& parsed) {
  if (parsed.IsScalar()) return YAML::Node(parsed.Scalar());
  YAML::Node list(YAML::NodeType::Sequence);
  for (const YAML::Node& item : parsed) list.push_back(FreshValue(item));
  return list;
}

bool IsValue(const YAML::Node& parsed) {
  if (parsed.IsScalar()) return true;
  if (!parsed.IsSequence()) return false;
  for (const YAML::Node& item : parsed) {
    if (!IsValue(item)) return false;
  }
  return true;
}

// A YAML::Node is a handle: taken by value, the tree it names is the one changed.
void ApplyOne(YAML::Node root,  // NOLINT(performance-unnecessary-value-param)
              const std::string& text, const std::string& source) {
  const auto refuse = [&](const std::string& why) {
    return InputError(Printable("--set " + text + ": " + why));
  };
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    throw refuse("give KEY=VALUE, e.g. pi.kp=500");
  }
  const std::string key = text.substr(0, equals);
  const std::string value_text = text.substr(equals + 1);
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw refuse("the value is not YAML (" + e.msg + ")");
  }
  if (!IsValue(parsed)) throw refuse("the value must be a number or a list, e.g. [0.5, 2]");

  const std::vector<std::string> parts = SplitKey(key);
  YAML::Node map = root;
  std::string path;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    path += (i == 0 ? "" : ".") + parts[i];
    const YAML::Node& lookup = map;  // const: a missing key is not created
    const YAML::Node child = lookup[parts[i]];
    if (!child.IsDefined()) {
      const std::string parent = i == 0 ? "the top level" : path.substr(0, path.rfind('.'));
      throw refuse("key '" + path + "' is not a key of " + source + " (" + parent +
                   " has: " + KeysOf(map) + ")");
    }
    const bool last = i + 1 == parts.size();
    if (last) {
      if (child.IsMap()) {
        throw refuse("key '" + path + "' is a section: give one of its keys (" + KeysOf(child) +
                     ")");
      }
      map[parts[i]] = FreshValue(parsed);
      return;
    }
    if (!child.IsMap()) throw refuse("key '" + path + "' is a value, it has no keys");
    map.reset(child);
  }
}

}  // namespace

void ApplyConfigOverrides(YAML::Node root,  // NOLINT(performance-unnecessary-value-param)
                          const std::vector<std::string>& overrides, const std::string& source) {
  if (overrides.empty()) return;
  if (!root.IsMap()) throw InputError(source + ": the top level must be a mapping");
  for (const std::string& text : overrides) ApplyOne(root, text, source);
}

std::string OverriddenSource(const std::string& source, const std::vector<std::string>& overrides) {
  std::string out = source;
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    out += (i == 0 ? " with --set " : ", --set ") + overrides[i];
  }
  return out;
}

ControllerConfig ParseControllerConfig(const std::string& yaml_text, const std::string& source,
                                       const std::vector<std::string>& overrides) {
  YAML::Node root = LoadControllerConfigYaml(yaml_text, source);
  ApplyConfigOverrides(root, overrides, source);
  return ReadControllerConfig(root, OverriddenSource(source, overrides));
}

ControllerConfig LoadControllerConfig(const std::string& path,
                                      const std::vector<std::string>& overrides) {
  return ParseControllerConfig(ReadBoundedFile(path, "controller config (YAML)", kMaxYamlBytes),
                               path, overrides);
}

}  // namespace nhms
