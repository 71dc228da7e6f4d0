#pragma once
// What MuJoCo 2.2.2 lacks: a plugin with states and a force on the load. Its states are the
// activations of its own dyntype="user" actuators, which only hold them: MuJoCo's actuator stage
// is off (flag actuation="disable"), and CallbackRegistry has every plugin write its rates into
// act_dot and add its force on the load in one mjcb_passive call per evaluation of the model.

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace nhms {

class ActuatorPlugin {
 public:
  virtual ~ActuatorPlugin() = default;

  // The actuator ids whose activations are this plugin's states.
  virtual std::vector<int> actuators() const = 0;

  // Writes d act / dt of its states into act_dot (indexed as d->act) and returns its force on
  // the load, N, along the load joint. Must be a pure function of d: RK4 evaluates it at four
  // stages per step.
  virtual mjtNum Evaluate(const mjData* d, mjtNum* act_dot) const = 0;
};

// A plugin state: dyntype user, gain 0, no bias, activation not clamped by MuJoCo. Throws
// InputError naming `source` and actuator `id` if it is configured otherwise. Its activation is
// d->act[ActivationIndex(m, id)].
void RequireStateActuator(const mjModel* m, int id, const std::string& source);

// Index of an actuator's activation in d->act.
inline int ActivationIndex(const mjModel* m, int actuator) { return actuator - (m->nu - m->na); }

}  // namespace nhms
