#pragma once
// A rig described by its datasheet figures (docs/identification.md, "The datasheet"), in their
// units, turned into the plant's parameters (docs/model.md) with the figure each came from.
// YAML: `model: NAME` and one cylinder's sections beside it (the model's only cylinder, unnamed, as
// in models/nhms.xml), or `cylinders:` mapping each name to its sections (named as in
// models/gantry.xml). A cylinder's sections: cylinder, valve, supply, oil, load, friction, and
// optionally sensors and mounting.

#include <string>
#include <vector>

namespace nhms {

// One parameter of the model and where it came from.
struct DerivedValue {
  std::string name;    // the custom numeric's (without the cylinder's "N/"), or mass, stiffness,
                       // damping, stroke (the joint's half-range)
  double value = 0;    // SI
  std::string origin;  // "rated flow 40 L/min at 35 bar per land (line 14): Q / sqrt(dp)"
};

struct CylinderDatasheet {
  std::string name;                  // empty: the model's only cylinder, unnamed
  bool vertical = false;             // mounting: the stroke along z, the load against gravity
  std::vector<DerivedValue> values;  // every custom numeric, then mass, stiffness, damping, stroke
  double Value(const std::string& name) const;  // logic_error if absent (a bug)
};

struct Datasheet {
  std::string model_name;
  std::string source;  // the file
  std::vector<CylinderDatasheet> cylinders;
};

// InputError "FILE:LINE: KEY ..." for a missing figure, one without its unit or with a unit of
// another dimension, an unknown key, a value out of range, a single-rod cylinder (the plant's
// cylinder has one area on both sides), or a file that is not YAML.
Datasheet ReadDatasheet(const std::string& path);

}  // namespace nhms
