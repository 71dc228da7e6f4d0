#pragma once
// What MuJoCo 2.2.2 lacks: a plugin that answers the user callbacks for its own actuators.
// CallbackRegistry routes mjcb_act_dyn / mjcb_act_bias to the plugin that owns the actuator id.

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

  // Force of a biastype="user" actuator (mjcb_act_bias), same purity rule.
  virtual mjtNum Bias(const mjModel* m, const mjData* d, int actuator) const = 0;
};

// Finds the actuators a plugin relies on and refuses ones configured otherwise; each throws
// InputError naming `source` and the actuator.

// A stateless actuator on the load joint whose force is the plugin's bias: gain 0, bias user.
int RequireForceActuator(const mjModel* m, const char* name, const std::string& source);

// A plugin state: dyntype user, gain 0, no bias, activation not clamped by MuJoCo.
// Returns the actuator id; its activation is d->act[id - (m->nu - m->na)].
int RequireStateActuator(const mjModel* m, const char* name, const std::string& source);

// Index of an actuator's activation in d->act.
inline int ActivationIndex(const mjModel* m, int actuator) { return actuator - (m->nu - m->na); }

}  // namespace nhms
