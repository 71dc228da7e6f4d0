#pragma once
// Signals exchanged between plant and controller once per control period, and the telemetry
// of each: plain structs, so that transport and tools need neither MuJoCo nor Eigen. SI throughout.

#include <array>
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

// The whole 7-state truth of one cylinder and its load (docs/model.md "States") plus the two
// forces on the load.
struct PlantState {
  double t = 0;
  double y = 0, v = 0;      // m, m/s
  double z = 0;             // bristle deflection, m
  double x_v = 0, w_v = 0;  // spool position (normalised), rate (1/s)
  double p_a = 0, p_b = 0;  // Pa
  double f_friction = 0;    // N, LuGre F_f (in the direction of v; acts on the load as -F_f)
  double f_hydraulic = 0;   // N, A p_L (the held A p_L while the inner loop is ideal)
};

// The filtered reference at t_k (docs/control.md "Reference").
struct Reference {
  double y = 0;    // y_r, m
  double dy = 0;   // dy_r/dt, m/s
  double ddy = 0;  // d2y_r/dt2, m/s^2
  // d^3 .. d^5 y_r / dt^3 .. dt^5 (m/s^3, m/s^4, m/s^5), for bs2's derivative terms.
  std::array<double, 3> higher{};
};

// What a controller exposes for telemetry (the NHMS_CONTROLLER_STATE message). Fields a
// controller does not have stay 0. Its estimates are listed once, in controller_state_fields.h.
struct ControllerState {
  double t = 0;
  Reference reference;                  // y_r, dy_r/dt, d2y_r/dt2
  double z1 = 0, z2 = 0;                // backstepping errors; pi: z1 = y - y_r
  std::array<double, 2> theta_hat{};    // 1/s^2, 1/s
  double rho_hat = 0;                   // M*/A*, kg/m^2
  double beta0_hat = 0, beta1_hat = 0;  // sigma_0*/M* (1/s^2), sigma_1*/M* (1/s)
  double zf0_hat = 0, zf1_hat = 0;      // filtered bristle estimates, m
  double p_l_desired = 0;               // Pa
  double u = 0;                         // V
  // Setpoints the scenario refused so far (beyond the stroke less its margin, or not finite):
  // filled in by the ControlNode, not the control law.
  long setpoints_refused = 0;
};

}  // namespace nhms
