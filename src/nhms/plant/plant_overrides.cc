#include "nhms/plant/plant_overrides.h"

#include <cmath>
#include <cstdio>

#include "nhms/core/errors.h"
#include "nhms/plant/model_names.h"

namespace nhms {
namespace {

int LoadJoint(const mjModel* m, const std::string& source) {
  const int joint = mj_name2id(m, mjOBJ_JOINT, kLoadJoint);
  if (joint < 0) {
    throw InputError(source + ": missing joint '" + kLoadJoint + "' (the load's slide joint)");
  }
  return joint;
}

// Where `name` lives in m's arrays (plain pointers: for reading and editing); null if nowhere.
mjtNum* Slot(const mjModel* m, const std::string& name, const std::string& source) {
  if (name == kMassParameter) return &m->body_mass[m->jnt_bodyid[LoadJoint(m, source)]];
  if (name == kStiffnessParameter) return &m->jnt_stiffness[LoadJoint(m, source)];
  if (name == kDampingParameter) return &m->dof_damping[m->jnt_dofadr[LoadJoint(m, source)]];
  const int numeric = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  if (numeric < 0 || m->numeric_size[numeric] != 1) return nullptr;
  return &m->numeric_data[m->numeric_adr[numeric]];
}

mjtNum* RequireSlot(const mjModel* m, const std::string& name, const std::string& source) {
  mjtNum* slot = Slot(m, name, source);
  if (slot == nullptr) {
    throw InputError(source + ": override '" + name +
                     "' is not a parameter of the model (a custom numeric, mass, stiffness or "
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
    if (o.name == kMassParameter && before > 0) {
      // A uniformly denser load: the inertia keeps its ratio to the mass.
      mjtNum* inertia = &m->body_inertia[3 * m->jnt_bodyid[LoadJoint(m, source)]];
      for (int i = 0; i < 3; ++i) inertia[i] *= *slot / before;
    }
  }
  mjData* d = mj_makeData(m);
  if (d == nullptr) throw RuntimeFault(source + ": MuJoCo could not allocate mjData");
  mj_setConst(m, d);
  mj_deleteData(d);
}

std::string Describe(const ParameterOverride& override_) {
  char text[64];
  std::snprintf(text, sizeof text,
                override_.kind == ParameterOverride::Kind::kFactor ? " x%.6g" : " %.6g",
                override_.amount);
  return override_.name + text;
}

}  // namespace nhms
