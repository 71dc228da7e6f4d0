#pragma once
// MuJoCo 2.2.2's user callbacks are process-global function pointers. CallbackRegistry owns
// mjcb_act_dyn and mjcb_passive: it routes each activation rate to the ActuatorPlugin registered
// for that (model, actuator id), and adds the registered plugins' forces to the passive force of
// the model's load joint, so several plants can live in one process. Models or actuator ids
// nobody registered get neutral answers (rate 0, no force): MuJoCo's own compiler steps a
// temporary mjData of every model it builds, before any plugin is registered for it.
//
// The callbacks are installed during static initialisation (MuJoCo reads them unsynchronised, so
// they must not change while any model steps); they answer exactly as MuJoCo does without
// callbacks (0) for everything not registered, so programs without plants are unaffected.
//
// Thread safety: Register/Unregister take a mutex. The callbacks run on the hot path (RK4 calls
// them at four stages per step), so each thread keeps the last model it looked up, validated by a
// generation counter that every registration change bumps: a hit costs one atomic load. A model
// must not be stepped while its own Registration is being destroyed.

#include <mujoco/mujoco.h>

#include <vector>

#include "plant/actuator_plugin.h"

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

  // Routes the actuators each plugin claims, and the plugins' forces to dof `load_dof`, summed in
  // the order given. Throws std::logic_error if the model is registered already, two plugins
  // claim one actuator, an id or the dof is out of range, or someone else's function sits in
  // mjcb_act_dyn / mjcb_passive.
  // The plugins must outlive the Registration.
  [[nodiscard]] static Registration Register(const mjModel* m, int load_dof,
                                             const std::vector<const ActuatorPlugin*>& plugins);

  // The functions installed as mjcb_act_dyn and mjcb_passive.
  static mjtNum ActivationRate(const mjModel* m, const mjData* d, int actuator);
  static void PassiveForce(const mjModel* m, mjData* d);
};

}  // namespace nhms
