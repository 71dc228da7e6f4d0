#pragma once
// MuJoCo 2.2.2's user callbacks are process-global function pointers. CallbackRegistry owns
// mjcb_passive and routes each call to the ActuatorPlugins registered for that model: they write
// their states' rates into d->act_dot and their forces are added to the passive force of their
// load's joint (one load per cylinder). Several plants can live in one process. Models nobody
// registered get no answer (no rate written, no force): MuJoCo's own compiler steps a temporary
// mjData of every model it builds, before any plugin is registered for it.
//
// The callback is installed during static initialisation (MuJoCo reads it unsynchronised, so it
// must not change while any model steps); it does nothing for models not registered, so programs
// without plants are unaffected.
//
// Thread safety: Register/Unregister take a mutex. The callback runs on the hot path (RK4 calls
// it at four stages per step), so each thread keeps the last model it looked up, validated by a
// generation counter that every registration change bumps: a hit costs one atomic load. A model
// must not be stepped while its own Registration is being destroyed.

#include <vector>

#include <mujoco/mujoco.h>

#include "nhms/plant/actuator_plugin.h"

namespace nhms {

class CallbackRegistry {
 public:
  // Keeps a model's plugins routed while alive. Move-only.
  class Registration {
   public:
    Registration() = default;
    ~Registration();
    Registration(Registration&& other) noexcept;
    Registration& operator=(Registration&& other) noexcept;
    Registration(const Registration&) = delete;
    Registration& operator=(const Registration&) = delete;

   private:
    friend class CallbackRegistry;
    explicit Registration(const mjModel* m) : model_(m) {}
    const mjModel* model_ = nullptr;
  };

  // The plugins acting on one dof, in the order their forces are summed.
  struct Load {
    int dof = 0;
    std::vector<const ActuatorPlugin*> plugins;
  };

  // Routes the model's passive callback to the plugins of every load, in the order given, and
  // each load's summed force to its dof. Throws std::logic_error if the model is registered
  // already, two plugins claim one actuator, an actuator id or a dof is out of range, MuJoCo's
  // actuator stage is on (it would overwrite act_dot), or someone else's function sits in
  // mjcb_passive.
  // The plugins must outlive the Registration.
  [[nodiscard]] static Registration Register(const mjModel* m, const std::vector<Load>& loads);

  // The function installed as mjcb_passive.
  static void PassiveForce(const mjModel* m, mjData* d);
};

}  // namespace nhms
