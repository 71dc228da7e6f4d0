#pragma once
// LuGre friction in the piston (seed eqs. 1-3, docs/model.md), as an ActuatorPlugin: one per
// cylinder. The bristle deflection z is the activation of its actuator "[N/]lugre_bristle"; the
// force -F_f acts on the cylinder's joint.

#include <memory>
#include <string>
#include <vector>

#include "nhms/plant/actuator_plugin.h"
#include "nhms/plant/cylinder_parts.h"
#include "nhms/plant/plant_parameters.h"

namespace nhms {

// The friction equations as pure functions of velocity v (m/s) and bristle deflection z (m).
class LuGreEquations {
 public:
  explicit LuGreEquations(const PlantParameters& p);

  // G(v) = F_c + (F_s - F_c) exp(-|v| / v_s), N: the steady friction at speed |v|.
  double StribeckForce(double v) const;
  // dz/dt = v - sigma_0 |v| z / G(v), m/s.
  double BristleRate(double v, double z) const;
  // F_f = sigma_0 z + sigma_1 dz/dt + sigma_2 v, N, in the direction of v (acts on the load as
  // -F_f).
  double Force(double v, double z) const { return ForceAt(v, z, BristleRate(v, z)); }
  // The same with dz/dt already known.
  double ForceAt(double v, double z, double bristle_rate) const {
    return sigma0_ * z + sigma1_ * bristle_rate + sigma2_ * v;
  }

 private:
  double sigma0_, sigma1_, sigma2_, f_coulomb_, f_static_, v_stribeck_;
};

class LuGreFriction final : public ActuatorPlugin {
 public:
  // The plugin of the cylinder `parts`, whose parameters are `p`; InputError naming `source` if
  // its actuator is configured otherwise.
  static std::unique_ptr<LuGreFriction> Create(const mjModel* m, const PlantParameters& p,
                                               const CylinderParts& parts,
                                               const std::string& source);

  // F_f at the state in d, N.
  double Force(const mjData* d) const;
  double BristleDeflection(const mjData* d) const { return d->act[bristle_act_]; }
  void SetBristleDeflection(mjData* d, double z) const { d->act[bristle_act_] = z; }

  std::vector<int> actuators() const override;
  // Rate of z; -F_f.
  mjtNum Evaluate(const mjData* d, mjtNum* act_dot) const override;

 private:
  LuGreFriction(const PlantParameters& p, int velocity_adr, int bristle_actuator, int bristle_act);
  LuGreEquations equations_;
  int velocity_adr_;      // qvel index of the cylinder's joint
  int bristle_actuator_;  // "[N/]lugre_bristle"
  int bristle_act_;       // its index in d->act
};

}  // namespace nhms
