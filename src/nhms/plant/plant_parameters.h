#pragma once
// Every parameter of one cylinder of the plant and its load (docs/model.md), read from the MJCF
// model so that one file describes the whole plant. Mass, stiffness and damping come from the
// cylinder's joint and its body; the rest from <custom><numeric name="[N/]..."/></custom>, all
// required but the sensor imperfections.

#include <string>

#include <mujoco/mujoco.h>

#include "nhms/plant/cylinder_parts.h"
#include "nhms/plant/sensor_noise.h"

namespace nhms {

struct PlantParameters {
  // Load (the cylinder's slide joint and the bodies it carries).
  double mass = 0;       // M, kg
  double stiffness = 0;  // k, N/m
  double damping = 0;    // d, N s/m
  double stroke = 0;     // joint range half-width, m

  // Cylinder and chambers.
  double area = 0;          // A, m^2 (both sides)
  double volume_a0 = 0;     // V_A0, m^3
  double volume_b0 = 0;     // V_B0, m^3
  double bulk_modulus = 0;  // beta, Pa
  double leakage = 0;       // C_l, m^3/(s Pa)

  // Servo valve.
  double u_max = 0;                // V
  double spool_omega = 0;          // w_sp, rad/s
  double spool_zeta = 0;           // zeta_sp
  double overlap = 0;              // x_ov, normalised spool stroke
  double flow_gain = 0;            // K_v, m^3/(s sqrt(Pa))
  double supply_pressure = 0;      // p_S, Pa (gauge)
  double tank_pressure = 0;        // p_T, Pa (gauge)
  double transition_pressure = 0;  // p_tr, Pa (laminar region)

  // LuGre friction.
  double sigma0 = 0;      // N/m
  double sigma1 = 0;      // N s/m
  double sigma2 = 0;      // N s/m
  double f_coulomb = 0;   // F_c, N
  double f_static = 0;    // F_s, N
  double v_stribeck = 0;  // v_s, m/s

  // Sensors: the optional custom numerics sensor_*; absent means off (seed 1).
  SensorNoise sensor_noise;

  // Reads and validates all of the above for `cylinder`; throws InputError naming the parameter
  // and the file.
  static PlantParameters FromModel(const mjModel* m, const CylinderParts& cylinder,
                                   const std::string& source);
};

}  // namespace nhms
