#pragma once
// Datasheet figures in the units a hydraulics engineer writes them ("40 L/min", "35 bar", "25 mm"),
// converted to SI. Each quantity has a dimension; a figure is accepted only with a unit of that
// dimension, so "35" (no unit) or "35 mm" for a pressure is refused, not guessed.

#include <string>
#include <vector>

namespace nhms {

enum class Dimension {
  kLength,         // m
  kArea,           // m^2
  kVolume,         // m^3
  kFlow,           // m^3/s
  kPressure,       // Pa
  kFrequency,      // Hz (a cycle rate; the model takes rad/s)
  kRatio,          // 1, a share: "%" or "1" (a bare "2" could mean 2 % or 200 %)
  kDimensionless,  // 1, a pure number such as a damping ratio: bare
  kVoltage,        // V
  kMass,           // kg
  kStiffness,      // N/m
  kDamping,        // N s/m
  kForce,          // N
  kVelocity,       // m/s
  kLeakage,        // m^3/(s Pa)
};

// The units accepted for a dimension, for messages: "m, mm, cm, um".
std::string UnitsOf(Dimension dimension);

// "40 L/min" -> 6.667e-4 for kFlow. InputError "WHERE: ..." when the text is not a number and a
// unit, the unit is missing, or it is not one of the dimension's.
double ParseQuantity(const std::string& text, Dimension dimension, const std::string& where);

}  // namespace nhms
