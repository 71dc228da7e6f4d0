#include "nhms/plant/cylinder_parts.h"

#include <algorithm>
#include <iterator>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

struct PartSlot {
  const char* name;
  int CylinderParts::*id;
};

// In the order messages report the first missing part.
constexpr PartSlot kParts[] = {
    {kBristleActuator, &CylinderParts::bristle},
    {kSpoolPositionActuator, &CylinderParts::spool_position},
    {kSpoolRateActuator, &CylinderParts::spool_rate},
    {kPressureAActuator, &CylinderParts::pressure_a},
    {kPressureBActuator, &CylinderParts::pressure_b},
};

const PartSlot* FindPart(const std::string& part) {
  for (const PartSlot& slot : kParts) {
    if (part == slot.name) return &slot;
  }
  return nullptr;
}

std::string ActuatorName(const mjModel* m, int id) { return m->names + m->name_actuatoradr[id]; }
std::string JointName(const mjModel* m, int id) { return m->names + m->name_jntadr[id]; }

// "'x', 'z'": the named cylinders.
std::string Quoted(const std::vector<CylinderParts>& cylinders) {
  std::string text;
  for (const CylinderParts& c : cylinders) {
    if (!c.name.empty()) text += (text.empty() ? "'" : ", '") + c.name + "'";
  }
  return text;
}

// The cylinder called `name`, added at the end when this is the first of its parts.
CylinderParts& CylinderOf(std::vector<CylinderParts>& cylinders, const std::string& name) {
  const auto found = std::find_if(cylinders.begin(), cylinders.end(),
                                  [&](const CylinderParts& c) { return c.name == name; });
  if (found != cylinders.end()) return *found;
  cylinders.push_back({});
  cylinders.back().name = name;
  return cylinders.back();
}

void AddActuator(const mjModel* m, int id, const std::string& source,
                 std::vector<CylinderParts>& cylinders) {
  const std::string name = ActuatorName(m, id);
  if (name.empty()) {
    throw InputError(source + ": actuator " + std::to_string(id) +
                     " has no name (every actuator is a part of a cylinder, docs/model.md)");
  }
  const auto [cylinder_name, part] = SplitPartName(name);
  const PartSlot* slot = FindPart(part);
  if (slot == nullptr) {
    throw InputError(source + ": actuator '" + name +
                     "' is no part of a cylinder (a part is [N/]lugre_bristle, spool_position, "
                     "spool_rate, pressure_a or pressure_b; forces need no actuator)");
  }
  CylinderParts& cylinder = CylinderOf(cylinders, cylinder_name);
  if (m->actuator_trntype[id] != mjTRN_JOINT) {
    throw InputError(source + ": " + cylinder.Prefix() + "actuator '" + name +
                     "' must act on a joint (joint=\"...\")");
  }
  cylinder.*(slot->id) = id;
}

void CheckComplete(const mjModel* m, const std::string& source, CylinderParts& cylinder) {
  for (const PartSlot& slot : kParts) {
    if (cylinder.*(slot.id) < 0) {
      throw InputError(source + ": " + cylinder.Prefix() + "missing actuator '" +
                       cylinder.Part(slot.name) + "'");
    }
  }
  const int first = cylinder.*(kParts[0].id);
  cylinder.joint = m->actuator_trnid[2 * first];
  for (const PartSlot& slot : kParts) {
    const int id = cylinder.*(slot.id);
    const int joint = m->actuator_trnid[2 * id];
    if (joint != cylinder.joint) {
      throw InputError(source + ": " + cylinder.Prefix() + "actuator '" + ActuatorName(m, id) +
                       "' is on joint '" + JointName(m, joint) + "', actuator '" +
                       ActuatorName(m, first) + "' on joint '" + JointName(m, cylinder.joint) +
                       "' (a cylinder's parts act on its one slide joint)");
    }
  }
}

void CheckNumericsHaveCylinders(const mjModel* m, const std::string& source,
                                const std::vector<CylinderParts>& cylinders) {
  for (int i = 0; i < m->nnumeric; ++i) {
    const std::string name = m->names + m->name_numericadr[i];
    const std::string cylinder = SplitPartName(name).first;
    if (std::any_of(cylinders.begin(), cylinders.end(),
                    [&](const CylinderParts& c) { return c.name == cylinder; })) {
      continue;
    }
    if (cylinder.empty()) {
      throw InputError(source + ": custom numeric '" + name + "' names no cylinder (the model's " +
                       "cylinders are " + Quoted(cylinders) + ": N/" + name + ")");
    }
    throw InputError(
        source + ": custom numeric '" + name + "' is of cylinder '" + cylinder +
        "', which has no actuators (the model's cylinders: " +
        (cylinders.front().name.empty() ? std::string("one, unnamed") : Quoted(cylinders)) + ")");
  }
}

}  // namespace

std::pair<std::string, std::string> SplitPartName(const std::string& name) {
  const auto separator = name.rfind(kCylinderSeparator);
  if (separator == std::string::npos) return {"", name};
  return {name.substr(0, separator), name.substr(separator + 1)};
}

std::vector<CylinderParts> FindCylinders(const mjModel* m, const std::string& source) {
  std::vector<CylinderParts> cylinders;
  for (int id = 0; id < m->nu; ++id) AddActuator(m, id, source, cylinders);
  if (cylinders.empty()) {
    throw InputError(source + ": missing actuator '" + std::string(kBristleActuator) +
                     "' (a model holds at least one cylinder)");
  }
  if (cylinders.size() > 1) {
    for (int id = 0; id < m->nu; ++id) {
      if (SplitPartName(ActuatorName(m, id)).first.empty()) {
        throw InputError(source + ": actuator '" + ActuatorName(m, id) +
                         "' is of no named cylinder, beside cylinders " + Quoted(cylinders) +
                         " (with several cylinders each part is N/part)");
      }
    }
  }
  for (CylinderParts& cylinder : cylinders) CheckComplete(m, source, cylinder);
  if (cylinders.size() > 1) {
    for (auto a = cylinders.begin(); a != cylinders.end(); ++a) {
      for (auto b = std::next(a); b != cylinders.end(); ++b) {
        if (a->joint == b->joint) {
          throw InputError(source + ": cylinders '" + a->name + "' and '" + b->name +
                           "' are both on joint '" + JointName(m, a->joint) +
                           "' (one cylinder per joint: the joint's load is its cylinder's)");
        }
      }
    }
  }
  CheckNumericsHaveCylinders(m, source, cylinders);
  return cylinders;
}

}  // namespace nhms
