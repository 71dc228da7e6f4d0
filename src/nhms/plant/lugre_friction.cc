#include "nhms/plant/lugre_friction.h"

#include <cmath>

#include "nhms/plant/model_names.h"

namespace nhms {

LuGreEquations::LuGreEquations(const PlantParameters& p)
    : sigma0_(p.sigma0),
      sigma1_(p.sigma1),
      sigma2_(p.sigma2),
      f_coulomb_(p.f_coulomb),
      f_static_(p.f_static),
      v_stribeck_(p.v_stribeck) {}

double LuGreEquations::StribeckForce(double v) const {
  return f_coulomb_ + (f_static_ - f_coulomb_) * std::exp(-std::abs(v) / v_stribeck_);
}

double LuGreEquations::BristleRate(double v, double z) const {
  return v - sigma0_ * std::abs(v) * z / StribeckForce(v);
}

std::unique_ptr<LuGreFriction> LuGreFriction::Create(const mjModel* m, const PlantParameters& p,
                                                     const std::string& source) {
  const int joint = mj_name2id(m, mjOBJ_JOINT, kLoadJoint);  // checked by PlantParameters
  const int bristle = RequireStateActuator(m, kBristleActuator, source);
  return std::unique_ptr<LuGreFriction>(new LuGreFriction(p, m->jnt_dofadr[joint], bristle,
                                                          ActivationIndex(m, bristle)));
}

LuGreFriction::LuGreFriction(const PlantParameters& p, int velocity_adr, int bristle_actuator,
                             int bristle_act)
    : equations_(p),
      velocity_adr_(velocity_adr),
      bristle_actuator_(bristle_actuator),
      bristle_act_(bristle_act) {}

double LuGreFriction::Force(const mjData* d) const {
  return equations_.Force(d->qvel[velocity_adr_], d->act[bristle_act_]);
}

std::vector<int> LuGreFriction::actuators() const { return {bristle_actuator_}; }

mjtNum LuGreFriction::Evaluate(const mjData* d, mjtNum* act_dot) const {
  const double v = d->qvel[velocity_adr_];
  const double z = d->act[bristle_act_];
  const double rate = equations_.BristleRate(v, z);
  act_dot[bristle_act_] = rate;
  return -equations_.ForceAt(v, z, rate);
}

}  // namespace nhms
