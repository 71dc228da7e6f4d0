#pragma once
// The controllers a program can run, by the name on its command line: the built-in ones
// (casc-lugre, casc, pi, bs2, casc-ff; docs/control.md) and any a program linking the library adds
// with RegisterController before it reads its config (README "Use it as a library").

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nhms/control/controller.h"
#include "nhms/control/controller_config.h"

namespace nhms {

struct ControllerSpec {
  std::string name;  // as on the command line, e.g. "casc-lugre"
  // Its top-level key in the controller config; several controllers may share one. The section
  // is optional in the file: it is needed only when the controller is built. Empty: it reads
  // only the shared keys (control_period, nominal_plant, ...).
  std::string config_section;
  // True when it sends a desired load pressure (ControlOutput::p_l_desired) for a pressure loop,
  // so that --ideal-inner-loop can stand in for that loop. Controllers that drive the valve
  // directly say false, and an ideal inner loop refuses them.
  bool sends_desired_pressure = false;
  // Builds it from a config that has its section (config.Section(config_section) reads it).
  std::function<std::unique_ptr<Controller>(const ControllerConfig&)> make;
  // Its control period, s; empty: the config's control_period.
  std::function<double(const ControllerConfig&)> period;
  // Its colour in every plot, a matplotlib colour ("tab:red", "#1f77b4"); empty: ControllerColour
  // gives it one of its own.
  std::string colour;
};

// Adds a controller. InputError if the name is taken or the spec is incomplete.
void RegisterController(ControllerSpec spec);

// The names MakeController accepts: the built-in ones first, then the added ones in order.
std::vector<std::string> ControllerNames();

// The names joined by `separator`, e.g. for a help text.
std::string JoinedControllerNames(const std::string& separator);

// The spec of `name`; InputError naming it and the valid names if there is none.
const ControllerSpec& FindController(const std::string& name);

// Throws as FindController does.
void RequireControllerName(const std::string& name);

// InputError if `name` is unknown or `config` lacks its section.
std::unique_ptr<Controller> MakeController(const std::string& name, const ControllerConfig& config);

// The colour of `name` in every plot: its spec's, else one of a palette no built-in uses, by the
// order it was added. InputError as FindController.
std::string ControllerColour(const std::string& name);

// Every controller's config section, for the config reader: the top-level keys it accepts.
std::vector<std::string> ControllerConfigSections();

}  // namespace nhms
