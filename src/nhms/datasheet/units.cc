#include "nhms/datasheet/units.h"

#include <cmath>
#include <cstdlib>
#include <utility>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

struct Unit {
  const char* name;
  double to_si;  // SI value of one of it
};

// Flow and leakage: a litre is 1e-3 m^3, a minute 60 s, a bar 1e5 Pa.
const std::vector<Unit>& UnitsFor(Dimension dimension) {
  static const std::vector<Unit> length{{"m", 1}, {"mm", 1e-3}, {"cm", 1e-2}, {"um", 1e-6}};
  static const std::vector<Unit> area{{"m^2", 1}, {"mm^2", 1e-6}, {"cm^2", 1e-4}};
  static const std::vector<Unit> volume{{"m^3", 1}, {"L", 1e-3}, {"cm^3", 1e-6}, {"mm^3", 1e-9}};
  static const std::vector<Unit> flow{{"m^3/s", 1}, {"L/min", 1e-3 / 60}, {"cm^3/s", 1e-6}};
  static const std::vector<Unit> pressure{{"Pa", 1}, {"kPa", 1e3}, {"MPa", 1e6}, {"bar", 1e5}};
  static const std::vector<Unit> frequency{{"Hz", 1}};
  static const std::vector<Unit> ratio{{"%", 1e-2}, {"1", 1}};
  static const std::vector<Unit> dimensionless{{"", 1}};
  static const std::vector<Unit> voltage{{"V", 1}};
  static const std::vector<Unit> mass{{"kg", 1}, {"g", 1e-3}};
  static const std::vector<Unit> stiffness{{"N/m", 1}, {"N/mm", 1e3}, {"kN/m", 1e3}};
  static const std::vector<Unit> damping{{"N s/m", 1}, {"N*s/m", 1}, {"kN s/m", 1e3}};
  static const std::vector<Unit> force{{"N", 1}, {"kN", 1e3}};
  static const std::vector<Unit> velocity{{"m/s", 1}, {"mm/s", 1e-3}};
  static const std::vector<Unit> leakage{
      {"m^3/(s Pa)", 1}, {"L/(min bar)", 1e-3 / 60 / 1e5}, {"cm^3/(s bar)", 1e-6 / 1e5}};
  switch (dimension) {
    case Dimension::kLength:
      return length;
    case Dimension::kArea:
      return area;
    case Dimension::kVolume:
      return volume;
    case Dimension::kFlow:
      return flow;
    case Dimension::kPressure:
      return pressure;
    case Dimension::kFrequency:
      return frequency;
    case Dimension::kRatio:
      return ratio;
    case Dimension::kDimensionless:
      return dimensionless;
    case Dimension::kVoltage:
      return voltage;
    case Dimension::kMass:
      return mass;
    case Dimension::kStiffness:
      return stiffness;
    case Dimension::kDamping:
      return damping;
    case Dimension::kForce:
      return force;
    case Dimension::kVelocity:
      return velocity;
    case Dimension::kLeakage:
      return leakage;
  }
  return length;  // unreachable: every dimension is above
}

std::string Trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

std::string UnitsOf(Dimension dimension) {
  std::string list;
  for (const Unit& unit : UnitsFor(dimension))
    list += (list.empty() ? "" : ", ") + std::string(unit.name);
  return list;
}

double ParseQuantity(const std::string& text, Dimension dimension, const std::string& where) {
  const std::string trimmed = Trim(text);
  const char* begin = trimmed.c_str();
  char* end = nullptr;
  const double number = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(number)) {
    throw InputError(where + ": '" + trimmed + "' is not a number with a unit (" +
                     UnitsOf(dimension) + ")");
  }
  const std::string unit = Trim(end);
  if (dimension == Dimension::kDimensionless) {
    if (!unit.empty()) {
      throw InputError(where + ": '" + trimmed + "' is a pure number; give it without a unit");
    }
    return number;
  }
  if (unit.empty()) {
    throw InputError(where + ": '" + trimmed + "' has no unit; give one of " + UnitsOf(dimension));
  }
  for (const Unit& u : UnitsFor(dimension)) {
    if (unit == u.name) return number * u.to_si;
  }
  throw InputError(where + ": unit '" + unit + "' of '" + trimmed + "' is not one of " +
                   UnitsOf(dimension));
}

}  // namespace nhms
