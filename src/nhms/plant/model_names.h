#pragma once
// The names by which the plugins find their parts of models/nhms.xml.

namespace nhms {

inline constexpr char kLoadJoint[] = "piston";  // slide joint of the load, qpos = y

// Stateful actuators (dyntype="user") whose activations are the plugin states.
inline constexpr char kBristleActuator[] = "lugre_bristle";   // z
inline constexpr char kSpoolPositionActuator[] = "spool_position";  // x_v; ctrl = valve voltage
inline constexpr char kSpoolRateActuator[] = "spool_rate";    // w_v
inline constexpr char kPressureAActuator[] = "pressure_a";    // p_A
inline constexpr char kPressureBActuator[] = "pressure_b";    // p_B

}  // namespace nhms
