#pragma once
// The names by which the plugins find their parts of a model (docs/model.md, "Cylinders"). The
// cylinder named N has the actuators "N/lugre_bristle", ..., and the custom numerics "N/area", ...;
// a model's only cylinder may go unnamed, its parts then plain "lugre_bristle", ...
// (models/nhms.xml).

#include <string>

namespace nhms {

// Stateful actuators (dyntype="user") whose activations are the plugin states.
inline constexpr char kBristleActuator[] = "lugre_bristle";         // z
inline constexpr char kSpoolPositionActuator[] = "spool_position";  // x_v; ctrl = valve voltage
inline constexpr char kSpoolRateActuator[] = "spool_rate";          // w_v
inline constexpr char kPressureAActuator[] = "pressure_a";          // p_A
inline constexpr char kPressureBActuator[] = "pressure_b";          // p_B

// Between a cylinder's name and its part's: "N/area".
inline constexpr char kCylinderSeparator = '/';

// "N/part", or "part" for the unnamed cylinder (N empty).
inline std::string PartName(const std::string& cylinder, const std::string& part) {
  return cylinder.empty() ? part : cylinder + kCylinderSeparator + part;
}

}  // namespace nhms
