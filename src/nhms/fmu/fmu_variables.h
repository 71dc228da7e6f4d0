#pragma once
// The variables of an nhms plant's FMU (docs/fmu.md), derived from the model alone, so that the
// generator (modelDescription.xml) and the FMU's library number them identically: per cylinder N
// (in the model's order, names prefixed "N/" as in nhms-sim's columns) the inputs u and f_ext,
// the outputs y, v, p_a, p_b, p_l, x_v, then the parameters: its custom numerics but the sensor
// ones (the outputs are the truth) and its load's mass, stiffness and damping.

#include <string>
#include <vector>

#include "nhms/plant/plant.h"

namespace nhms {

struct FmuVariable {
  enum class Causality { kInput, kOutput, kParameter };
  // What the value is, per cylinder.
  enum class Quantity {
    kVoltage,
    kExternalForce,
    kY,
    kV,
    kPressureA,
    kPressureB,
    kLoadPressure,
    kSpoolPosition,
    kParameter
  };
  std::string name;          // "u", "x_axis/p_a", "mass", ...
  unsigned value_reference;  // its index in FmuVariables
  Causality causality;
  Quantity quantity;
  int cylinder;
  std::string unit;  // "" for a quantity of dimension 1
  std::string description;
  double start = 0;  // inputs and parameters: the model's value; outputs have none
};

// Every variable of the FMU of `plant` as loaded (no overrides), in value-reference order.
std::vector<FmuVariable> FmuVariables(const Plant& plant);

}  // namespace nhms
