#include "nhms/plant/actuator_plugin.h"

#include "nhms/core/errors.h"

namespace nhms {
namespace {

void Require(bool ok, const std::string& name, const std::string& source, const char* rule) {
  if (!ok) throw InputError(source + ": actuator '" + name + "' must have " + rule);
}

bool HasZeroGain(const mjModel* m, int id) {
  return m->actuator_gaintype[id] == mjGAIN_FIXED && m->actuator_gainprm[id * mjNGAIN] == 0;
}

}  // namespace

void RequireStateActuator(const mjModel* m, int id, const std::string& source) {
  const std::string name = m->names + m->name_actuatoradr[id];
  Require(m->actuator_dyntype[id] == mjDYN_USER, name, source, "dyntype=\"user\"");
  Require(HasZeroGain(m, id), name, source, "gaintype=\"fixed\" gainprm=\"0\"");
  Require(m->actuator_biastype[id] == mjBIAS_NONE, name, source, "biastype=\"none\"");
  Require(!m->actuator_actlimited[id], name, source, "actlimited=\"false\"");
}

}  // namespace nhms
