#include "nhms/plant/hydraulic_actuator.h"

#include <algorithm>
#include <cmath>

#include "nhms/core/errors.h"
#include "nhms/plant/model_names.h"

namespace nhms {

double OrificeRoot(double dp, double p_tr) {
  return dp / std::sqrt(std::sqrt(dp * dp + p_tr * p_tr));
}

HydraulicEquations::HydraulicEquations(const PlantParameters& p)
    : area_(p.area),
      volume_a0_(p.volume_a0),
      volume_b0_(p.volume_b0),
      bulk_modulus_(p.bulk_modulus),
      leakage_(p.leakage),
      u_max_(p.u_max),
      spool_omega_(p.spool_omega),
      spool_zeta_(p.spool_zeta),
      overlap_(p.overlap),
      flow_gain_(p.flow_gain),
      supply_pressure_(p.supply_pressure),
      tank_pressure_(p.tank_pressure),
      transition_pressure_(p.transition_pressure) {}

double HydraulicEquations::SaturatedVoltage(double u) const {
  return std::clamp(u, -u_max_, u_max_);
}

double HydraulicEquations::SpoolAcceleration(double u, double x_v, double w_v) const {
  return spool_omega_ * spool_omega_ * (SaturatedVoltage(u) / u_max_ - x_v) -
         2 * spool_zeta_ * spool_omega_ * w_v;
}

HydraulicEquations::Opening HydraulicEquations::OpeningOf(double x_v) const {
  const double x_c = std::clamp(x_v, -1.0, 1.0);
  const double x_e = std::copysign(std::max(std::abs(x_c) - overlap_, 0.0), x_c);
  return {std::max(x_e, 0.0), std::max(-x_e, 0.0)};
}

// At most one land pair is open (x+ x- = 0): the closed one's term is 0 * r, which adds nothing,
// so its two square roots are skipped.
double HydraulicEquations::FlowA(double x_v, double p_a) const {
  const Opening x = OpeningOf(x_v);
  const double p_tr = transition_pressure_;
  if (x.plus > 0) return flow_gain_ * (x.plus * OrificeRoot(supply_pressure_ - p_a, p_tr));
  if (x.minus > 0) return flow_gain_ * -(x.minus * OrificeRoot(p_a - tank_pressure_, p_tr));
  return 0;
}

double HydraulicEquations::FlowB(double x_v, double p_b) const {
  const Opening x = OpeningOf(x_v);
  const double p_tr = transition_pressure_;
  if (x.minus > 0) return flow_gain_ * (x.minus * OrificeRoot(supply_pressure_ - p_b, p_tr));
  if (x.plus > 0) return flow_gain_ * -(x.plus * OrificeRoot(p_b - tank_pressure_, p_tr));
  return 0;
}

double HydraulicEquations::PressureRateA(double y, double v, double x_v, double p_a,
                                         double p_b) const {
  const double volume = volume_a0_ + area_ * y;
  return bulk_modulus_ / volume * (FlowA(x_v, p_a) - area_ * v - leakage_ * (p_a - p_b));
}

double HydraulicEquations::PressureRateB(double y, double v, double x_v, double p_a,
                                         double p_b) const {
  const double volume = volume_b0_ - area_ * y;
  return bulk_modulus_ / volume * (FlowB(x_v, p_b) + area_ * v + leakage_ * (p_a - p_b));
}

std::unique_ptr<HydraulicActuator> HydraulicActuator::Create(const mjModel* m,
                                                             const PlantParameters& p,
                                                             const CylinderParts& parts,
                                                             const std::string& source) {
  for (int id : {parts.spool_position, parts.spool_rate, parts.pressure_a, parts.pressure_b}) {
    RequireStateActuator(m, id, source);
  }
  if (m->actuator_ctrllimited[parts.spool_position]) {
    throw InputError(source + ": actuator '" + parts.Part(kSpoolPositionActuator) +
                     "' must have ctrllimited=\"false\" (the valve saturates at u_max)");
  }
  return std::unique_ptr<HydraulicActuator>(
      new HydraulicActuator(m, p, parts.joint, parts.spool_position, parts.spool_rate,
                            parts.pressure_a, parts.pressure_b));
}

HydraulicActuator::HydraulicActuator(const mjModel* m, const PlantParameters& p, int joint,
                                     int spool_position, int spool_rate, int pressure_a,
                                     int pressure_b)
    : equations_(p),
      position_adr_(m->jnt_qposadr[joint]),
      velocity_adr_(m->jnt_dofadr[joint]),
      spool_position_(spool_position),
      spool_rate_(spool_rate),
      pressure_a_(pressure_a),
      pressure_b_(pressure_b),
      x_v_act_(ActivationIndex(m, spool_position)),
      w_v_act_(ActivationIndex(m, spool_rate)),
      p_a_act_(ActivationIndex(m, pressure_a)),
      p_b_act_(ActivationIndex(m, pressure_b)) {}

HydraulicActuator::State HydraulicActuator::StateOf(const mjData* d) const {
  return {d->act[x_v_act_], d->act[w_v_act_], d->act[p_a_act_], d->act[p_b_act_]};
}

void HydraulicActuator::SetState(mjData* d, const State& s) const {
  d->act[x_v_act_] = s.x_v;
  d->act[w_v_act_] = s.w_v;
  d->act[p_a_act_] = s.p_a;
  d->act[p_b_act_] = s.p_b;
}

double HydraulicActuator::Force(const mjData* d) const {
  if (ideal_inner_loop_) return equations_.Force(load_pressure_command_, 0);
  return equations_.Force(d->act[p_a_act_], d->act[p_b_act_]);
}

std::vector<int> HydraulicActuator::actuators() const {
  return {spool_position_, spool_rate_, pressure_a_, pressure_b_};
}

mjtNum HydraulicActuator::Evaluate(const mjData* d, mjtNum* act_dot) const {
  if (ideal_inner_loop_) {
    act_dot[x_v_act_] = act_dot[w_v_act_] = act_dot[p_a_act_] = act_dot[p_b_act_] = 0;
    return Force(d);
  }
  const double* act = d->act;
  const double y = d->qpos[position_adr_];
  const double v = d->qvel[velocity_adr_];
  act_dot[x_v_act_] = act[w_v_act_];
  act_dot[w_v_act_] =
      equations_.SpoolAcceleration(d->ctrl[spool_position_], act[x_v_act_], act[w_v_act_]);
  act_dot[p_a_act_] = equations_.PressureRateA(y, v, act[x_v_act_], act[p_a_act_], act[p_b_act_]);
  act_dot[p_b_act_] = equations_.PressureRateB(y, v, act[x_v_act_], act[p_a_act_], act[p_b_act_]);
  return equations_.Force(act[p_a_act_], act[p_b_act_]);
}

}  // namespace nhms
