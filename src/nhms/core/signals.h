#pragma once
// Signals exchanged between plant and controller once per control period. SI throughout.

#include <cstdint>

namespace nhms {

// What the controller measures at t_k (docs/model.md "Sensors").
struct SensorSample {
  double t = 0;    // simulation time, s
  double y = 0;    // load position, m
  double v = 0;    // load velocity, m/s
  double p_a = 0;  // chamber A pressure (gauge), Pa
  double p_b = 0;  // chamber B pressure (gauge), Pa
  double load_pressure() const { return p_a - p_b; }
};

// What the controller asks for, held over [t_k, t_k+1) (zero-order hold).
struct ControlOutput {
  double u = 0;            // valve voltage, V (applied by a real inner loop)
  double p_l_desired = 0;  // desired load pressure, Pa (applied by an ideal inner loop)
};

}  // namespace nhms
