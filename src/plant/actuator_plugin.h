#pragma once
// What MuJoCo 2.2.2 lacks: a plugin with states and a force on the load. Its states are the
// activations of its own dyntype="user" actuators; CallbackRegistry routes mjcb_act_dyn to the
// plugin that owns the actuator id, and adds every plugin's force on the load in mjcb_passive.

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace nhms {

class ActuatorPlugin {
 public:
  virtual ~ActuatorPlugin() = default;

  // The actuator ids this plugin answers for.
  virtual std::vector<int> actuators() const = 0;

  // d act / dt of a dyntype="user" actuator (mjcb_act_dyn). Must be a pure function of (m, d):
  // RK4 evaluates it at four stages per step.
  virtual mjtNum ActivationRate(const mjModel* m, const mjData* d, int actuator) const = 0;

  // The plugin's force on the load, N, along the load joint (added to its passive force in
  // mjcb_passive), same purity rule.
  virtual mjtNum LoadForce(const mjData* d) const = 0;
};

// A plugin state: dyntype user, gain 0, no bias, activation not clamped by MuJoCo. Throws
// InputError naming `source` and the actuator if it is missing or configured otherwise.
// Returns the actuator id; its activation is d->act[ActivationIndex(m, id)].
int RequireStateActuator(const mjModel* m, const char* name, const std::string& source);

// Index of an actuator's activation in d->act.
inline int ActivationIndex(const mjModel* m, int actuator) { return actuator - (m->nu - m->na); }

}  // namespace nhms
