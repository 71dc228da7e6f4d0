#pragma once
// Servo valve and double-rod cylinder (docs/model.md), as an ActuatorPlugin: one per cylinder.
// States x_v, w_v, p_A, p_B are the activations of its actuators "[N/]spool_position",
// "spool_rate", "pressure_a", "pressure_b"; the valve voltage is the ctrl of "spool_position"; the
// force A p_L acts on the cylinder's joint.

#include <memory>
#include <string>
#include <vector>

#include "nhms/plant/actuator_plugin.h"
#include "nhms/plant/cylinder_parts.h"
#include "nhms/plant/plant_parameters.h"

namespace nhms {

// r(dp) = dp / (dp^2 + p_tr^2)^(1/4): sign(dp) sqrt|dp| for |dp| >> p_tr, linear with slope
// 1/sqrt(p_tr) near 0 (laminar), C-infinity everywhere. sqrt(Pa).
double OrificeRoot(double dp, double p_tr);

// The valve and chamber equations as pure functions of the state. SI; x_v normalised.
class HydraulicEquations {
 public:
  explicit HydraulicEquations(const PlantParameters& p);

  struct Opening {
    double plus = 0;   // x+: P->A and B->T lands open
    double minus = 0;  // x-: P->B and A->T lands open
  };

  double SaturatedVoltage(double u) const;  // clamp(u, -u_max, u_max), V
  // dw_v/dt = w_sp^2 (u_s / u_max - x_v) - 2 zeta_sp w_sp w_v, 1/s^2.
  double SpoolAcceleration(double u, double x_v, double w_v) const;
  // Stroke clamp and overlap dead zone.
  Opening OpeningOf(double x_v) const;
  double FlowA(double x_v, double p_a) const;  // Q_A into chamber A, m^3/s
  double FlowB(double x_v, double p_b) const;  // Q_B into chamber B, m^3/s
  // dp_A/dt = beta / V_A (Q_A - A v - Q_L), Pa/s; y, v of the load.
  double PressureRateA(double y, double v, double x_v, double p_a, double p_b) const;
  // dp_B/dt = beta / V_B (Q_B + A v + Q_L), Pa/s.
  double PressureRateB(double y, double v, double x_v, double p_a, double p_b) const;
  double Force(double p_a, double p_b) const { return area_ * (p_a - p_b); }  // A p_L, N

 private:
  double area_, volume_a0_, volume_b0_, bulk_modulus_, leakage_;
  double u_max_, spool_omega_, spool_zeta_, overlap_, flow_gain_;
  double supply_pressure_, tank_pressure_, transition_pressure_;
};

class HydraulicActuator final : public ActuatorPlugin {
 public:
  // The plugin of the cylinder `parts`, whose parameters are `p`; InputError naming `source` if
  // an actuator is configured otherwise.
  static std::unique_ptr<HydraulicActuator> Create(const mjModel* m, const PlantParameters& p,
                                                   const CylinderParts& parts,
                                                   const std::string& source);

  struct State {
    double x_v = 0, w_v = 0;  // normalised, 1/s
    double p_a = 0, p_b = 0;  // Pa
  };

  // Valve mode (the default): the valve voltage in d->ctrl[spool_actuator()] drives the spool.
  void UseValve() { ideal_inner_loop_ = false; }
  // Ideal inner loop: the force is A p_l (Pa) exactly; spool and chamber states are frozen.
  // Like ctrl, this is an input the callbacks read; change it only between steps.
  void HoldLoadPressure(double p_l) {
    ideal_inner_loop_ = true;
    load_pressure_command_ = p_l;
  }

  State StateOf(const mjData* d) const;
  void SetState(mjData* d, const State& s) const;
  double Force(const mjData* d) const;  // on the load, N
  int spool_actuator() const { return spool_position_; }

  std::vector<int> actuators() const override;
  // Rates of x_v, w_v, p_A, p_B (all 0 with the ideal inner loop: the states are frozen); A p_L.
  mjtNum Evaluate(const mjData* d, mjtNum* act_dot) const override;

 private:
  HydraulicActuator(const mjModel* m, const PlantParameters& p, int joint, int spool_position,
                    int spool_rate, int pressure_a, int pressure_b);
  HydraulicEquations equations_;
  int position_adr_, velocity_adr_;  // qpos, qvel index of the cylinder's joint
  int spool_position_, spool_rate_, pressure_a_, pressure_b_;  // actuator ids
  int x_v_act_, w_v_act_, p_a_act_, p_b_act_;                  // indices in d->act
  bool ideal_inner_loop_ = false;
  double load_pressure_command_ = 0;  // Pa, ideal inner loop only
};

}  // namespace nhms
