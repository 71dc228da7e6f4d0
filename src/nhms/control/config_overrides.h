#pragma once
// --set KEY=VALUE (nhms-run, nhms-ctrl, nhms-sim, nhms-sweep; docs/interfaces.md): a one-off
// change to a controller config without an edited copy of the file. KEY is the dotted path of a
// key the file has (pi.kp, casc.pid.kd, setpoint.margin), VALUE a number or a list in YAML
// ([0.5, 2]). The changed config is then read as strictly as the file itself
// (ParseControllerConfig): a wrong type or range is the same one line naming the key, and the
// config's source says which overrides it carries.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "nhms/control/controller_config.h"

namespace nhms {

// Applies each "KEY=VALUE" in order to the parsed file `root` (`source` names it). InputError
// naming the override and the key when it is not KEY=VALUE, when the file has no such key (the
// keys there are listed), when the key is a section rather than a value, or when the value is not
// a number or a list.
void ApplyConfigOverrides(YAML::Node root, const std::vector<std::string>& overrides,
                          const std::string& source);

// The source of a config read with overrides, for its messages:
// "config/controllers.yaml with --set pi.kp=500".
std::string OverriddenSource(const std::string& source, const std::vector<std::string>& overrides);

// ParseControllerConfig of the text with the overrides applied; what programs, the Python
// bindings and tuners call.
ControllerConfig ParseControllerConfig(const std::string& yaml_text, const std::string& source,
                                       const std::vector<std::string>& overrides);

// LoadControllerConfig with the overrides applied.
ControllerConfig LoadControllerConfig(const std::string& path,
                                      const std::vector<std::string>& overrides);

}  // namespace nhms
