#pragma once
// MuJoCo 2.2.2's actuator callbacks are process-global function pointers. CallbackRegistry owns
// them and routes each call to the ActuatorPlugin registered for that (model, actuator id), so
// several plants can live in one process. Models or actuator ids nobody registered get neutral
// answers (0): MuJoCo's own compiler steps a temporary mjData of every model it builds, before
// any plugin is registered for it.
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

  // Routes the actuators each plugin claims. Throws std::logic_error if the model is registered
  // already, two plugins claim one actuator, an id is out of range, or someone else's function
  // sits in mjcb_act_dyn / mjcb_act_bias.
  // The plugins must outlive the Registration.
  [[nodiscard]] static Registration Register(const mjModel* m,
                                             const std::vector<const ActuatorPlugin*>& plugins);

  // The functions installed as mjcb_act_dyn and mjcb_act_bias.
  static mjtNum ActivationRate(const mjModel* m, const mjData* d, int actuator);
  static mjtNum Bias(const mjModel* m, const mjData* d, int actuator);
};

}  // namespace nhms
