#pragma once
// The plant variations a spec describes, in the order the rows come out: each named case (or
// the nominal plant alone), combined with each grid point (the last axis fastest) or each
// random draw.

#include <string>
#include <vector>

#include "nhms/plant/plant_overrides.h"
#include "nhms/sweep/sweep_spec.h"

namespace nhms {

struct PlantCase {
  std::string name;  // "M x2", "mass x0.5, bulk_modulus x1.5", "random 3"
  PlantOverrides overrides;
};

// InputError naming the spec and the case if a case sets a parameter that the grid or the box
// also sweeps.
std::vector<PlantCase> ExpandCases(const SweepSpec& spec);

// The parameters a row reports the value of: the swept axes, then those the named cases set,
// each once, in the order they first appear.
std::vector<std::string> ReportedParameters(const SweepSpec& spec);

}  // namespace nhms
