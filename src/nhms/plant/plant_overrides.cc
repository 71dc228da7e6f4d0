#include "nhms/plant/plant_overrides.h"

#include <cmath>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/plant/cylinder_parts.h"

namespace nhms {
namespace {

// The joint of the cylinder that `[N/]parameter` names; -1 if the model has no such cylinder.
int JointOf(const std::string& cylinder, const std::vector<CylinderParts>& cylinders) {
  for (const CylinderParts& c : cylinders) {
    if (c.name == cylinder) return c.joint;
  }
  return -1;
}

// Where `name` lives in m's arrays (plain pointers: for reading and editing); null if nowhere.
mjtNum* Slot(const mjModel* m, const std::string& name, const std::string& source) {
  const auto [cylinder, parameter] = SplitPartName(name);
  if (parameter == kMassParameter || parameter == kStiffnessParameter ||
      parameter == kDampingParameter) {
    const int joint = JointOf(cylinder, FindCylinders(m, source));
    if (joint < 0) return nullptr;
    if (parameter == kMassParameter) return &m->body_mass[m->jnt_bodyid[joint]];
    if (parameter == kStiffnessParameter) return &m->jnt_stiffness[joint];
    return &m->dof_damping[m->jnt_dofadr[joint]];
  }
  const int numeric = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  if (numeric < 0 || m->numeric_size[numeric] != 1) return nullptr;
  return &m->numeric_data[m->numeric_adr[numeric]];
}

mjtNum* RequireSlot(const mjModel* m, const std::string& name, const std::string& source) {
  mjtNum* slot = Slot(m, name, source);
  if (slot == nullptr) {
    throw InputError(source + ": override '" + name +
                     "' is not a parameter of the model (a custom numeric, [N/]mass, stiffness or "
                     "damping)");
  }
  return slot;
}

}  // namespace

double ModelParameter(const mjModel* m, const std::string& name, const std::string& source) {
  return *RequireSlot(m, name, source);
}

void ApplyOverrides(mjModel* m, const PlantOverrides& overrides, const std::string& source) {
  if (overrides.empty()) return;
  for (const ParameterOverride& o : overrides) {
    mjtNum* slot = RequireSlot(m, o.name, source);
    if (!std::isfinite(o.amount)) {
      throw InputError(source + ": override '" + Describe(o) + "' must be finite");
    }
    const double before = *slot;
    *slot = o.kind == ParameterOverride::Kind::kFactor ? before * o.amount : o.amount;
    if (SplitPartName(o.name).second == kMassParameter && before > 0) {
      // A uniformly denser load: the inertia keeps its ratio to the mass.
      const auto body = slot - m->body_mass;  // the slot is the body's mass
      mjtNum* inertia = &m->body_inertia[3 * body];
      for (int i = 0; i < 3; ++i) inertia[i] *= *slot / before;
    }
  }
  mjData* d = mj_makeData(m);
  if (d == nullptr) throw RuntimeFault(source + ": MuJoCo could not allocate mjData");
  mj_setConst(m, d);
  mj_deleteData(d);
}

std::string Describe(const ParameterOverride& override_) {
  return override_.name + (override_.kind == ParameterOverride::Kind::kFactor ? " x" : " ") +
         FormatNumber(override_.amount, 6);
}

}  // namespace nhms
