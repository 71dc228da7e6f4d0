#pragma once
// Where each cylinder of a model sits (docs/model.md, "Cylinders"): its five state actuators and
// the slide joint they act on. Found by name once, when the model loads; the plugins keep the ids.

#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "nhms/plant/model_names.h"

namespace nhms {

struct CylinderParts {
  std::string name;  // N; empty: the model's only cylinder, unnamed
  int joint = -1;    // the slide joint (the load) its actuators act on
  // Actuator ids.
  int bristle = -1, spool_position = -1, spool_rate = -1, pressure_a = -1, pressure_b = -1;

  std::string Part(const std::string& part) const { return PartName(name, part); }
  // "cylinder 'N': " for messages; empty for the unnamed cylinder.
  std::string Prefix() const { return name.empty() ? "" : "cylinder '" + name + "': "; }
};

// {cylinder, part} of "N/part" (split at the last separator); {"", name} without one.
std::pair<std::string, std::string> SplitPartName(const std::string& name);

// Every cylinder of m, in the order of their first actuators. InputError naming `source`, the
// cylinder and the part, for anything that would leave a part inert: an actuator that is no part
// of a cylinder, a cylinder with a part missing or not on a joint, parts of one cylinder on
// different joints, two cylinders on one joint, an unnamed cylinder beside named ones, a custom
// numeric of a cylinder that has no actuators, and a model without a cylinder. The joints
// themselves and the numerics' values are checked by PlantParameters.
std::vector<CylinderParts> FindCylinders(const mjModel* m, const std::string& source);

}  // namespace nhms
