#include "nhms/plant/actuator_plugin.h"

#include "nhms/core/errors.h"

namespace nhms {
namespace {

int FindActuator(const mjModel* m, const char* name, const std::string& source) {
  const int id = mj_name2id(m, mjOBJ_ACTUATOR, name);
  if (id < 0) throw InputError(source + ": missing actuator '" + name + "'");
  return id;
}

void Require(bool ok, const char* name, const std::string& source, const char* rule) {
  if (!ok) throw InputError(source + ": actuator '" + name + "' must have " + rule);
}

bool HasZeroGain(const mjModel* m, int id) {
  return m->actuator_gaintype[id] == mjGAIN_FIXED && m->actuator_gainprm[id * mjNGAIN] == 0;
}

}  // namespace

int RequireStateActuator(const mjModel* m, const char* name, const std::string& source) {
  const int id = FindActuator(m, name, source);
  Require(m->actuator_dyntype[id] == mjDYN_USER, name, source, "dyntype=\"user\"");
  Require(HasZeroGain(m, id), name, source, "gaintype=\"fixed\" gainprm=\"0\"");
  Require(m->actuator_biastype[id] == mjBIAS_NONE, name, source, "biastype=\"none\"");
  Require(!m->actuator_actlimited[id], name, source, "actlimited=\"false\"");
  return id;
}

}  // namespace nhms
