#pragma once
// Plant parameters changed from what the model file says, e.g. for the robustness cases of
// docs/control.md: any custom numeric by its name, the load's "mass", the joint's "stiffness" and
// "damping" (cylinder N's: "N/mass", ...), each as a factor (x the file's value) or as a value.
// They edit the loaded mjModel before the parameters are read and validated, so an override is
// checked like the file is.

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace nhms {

struct ParameterOverride {
  enum class Kind { kFactor, kValue };
  std::string name;  // "bulk_modulus", "mass", ...
  Kind kind = Kind::kFactor;
  double amount = 1;  // the factor, or the value in the parameter's unit (SI)
};

using PlantOverrides = std::vector<ParameterOverride>;

// The load's body and joint parameters an override may name besides the custom numerics, as
// themselves for the unnamed cylinder, "N/mass" etc. for cylinder N.
inline constexpr char kMassParameter[] = "mass";            // body_mass of the load, kg
inline constexpr char kStiffnessParameter[] = "stiffness";  // jnt_stiffness, N/m
inline constexpr char kDampingParameter[] = "damping";      // dof_damping, N s/m

// The value of `name` in m. InputError naming it and `source` if the model has no such parameter.
double ModelParameter(const mjModel* m, const std::string& name, const std::string& source);

// Edits m, then recomputes MuJoCo's derived constants (body_subtreemass, the inverse weights of
// the limit constraint, ...) with mj_setConst. No overrides: m is left untouched, so the model
// steps exactly as loaded. InputError for an unknown name or an amount that is not finite.
void ApplyOverrides(mjModel* m, const PlantOverrides& overrides, const std::string& source);

// "mass x2", "supply_pressure 7e+06": for names of cases and messages.
std::string Describe(const ParameterOverride& override_);

}  // namespace nhms
