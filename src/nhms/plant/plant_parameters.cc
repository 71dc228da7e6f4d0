#include "nhms/plant/plant_parameters.h"

#include <cmath>
#include <string>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"

namespace nhms {
namespace {

enum class Bound { kPositive, kNonNegative, kFraction };  // > 0, >= 0, [0, 1)

struct CustomNumeric {
  const char* name;
  double PlantParameters::*field;
  Bound bound;
  const char* meaning;  // symbol and unit, for "missing" messages
};

// The custom numerics docs/model.md defines; any other <numeric> in the model is refused.
constexpr CustomNumeric kCustomNumerics[] = {
    {"area", &PlantParameters::area, Bound::kPositive, "A, m^2"},
    {"volume_a0", &PlantParameters::volume_a0, Bound::kPositive, "V_A0, m^3"},
    {"volume_b0", &PlantParameters::volume_b0, Bound::kPositive, "V_B0, m^3"},
    {"bulk_modulus", &PlantParameters::bulk_modulus, Bound::kPositive, "beta, Pa"},
    {"leakage", &PlantParameters::leakage, Bound::kNonNegative, "C_l, m^3/(s Pa)"},
    {"u_max", &PlantParameters::u_max, Bound::kPositive, "u_max, V"},
    {"spool_omega", &PlantParameters::spool_omega, Bound::kPositive, "w_sp, rad/s"},
    {"spool_zeta", &PlantParameters::spool_zeta, Bound::kPositive, "zeta_sp"},
    {"overlap", &PlantParameters::overlap, Bound::kFraction, "x_ov, fraction of stroke"},
    {"flow_gain", &PlantParameters::flow_gain, Bound::kPositive, "K_v, m^3/(s sqrt(Pa))"},
    {"supply_pressure", &PlantParameters::supply_pressure, Bound::kPositive, "p_S, Pa"},
    {"tank_pressure", &PlantParameters::tank_pressure, Bound::kNonNegative, "p_T, Pa"},
    {"transition_pressure", &PlantParameters::transition_pressure, Bound::kPositive, "p_tr, Pa"},
    {"sigma0", &PlantParameters::sigma0, Bound::kPositive, "sigma_0, N/m"},
    {"sigma1", &PlantParameters::sigma1, Bound::kNonNegative, "sigma_1, N s/m"},
    {"sigma2", &PlantParameters::sigma2, Bound::kNonNegative, "sigma_2, N s/m"},
    {"f_coulomb", &PlantParameters::f_coulomb, Bound::kPositive, "F_c, N"},
    {"f_static", &PlantParameters::f_static, Bound::kPositive, "F_s, N"},
    {"v_stribeck", &PlantParameters::v_stribeck, Bound::kPositive, "v_s, m/s"},
};

// The sensor imperfections: optional, 0 (off) when absent.
struct SensorNumeric {
  const char* name;
  double SensorNoise::*field;
};

constexpr SensorNumeric kSensorNumerics[] = {
    {"sensor_position_std", &SensorNoise::position_std},
    {"sensor_velocity_std", &SensorNoise::velocity_std},
    {"sensor_pressure_std", &SensorNoise::pressure_std},
    {"sensor_position_quantum", &SensorNoise::position_quantum},
    {"sensor_velocity_quantum", &SensorNoise::velocity_quantum},
    {"sensor_pressure_quantum", &SensorNoise::pressure_quantum},
};

// The noise generator's seed, a whole number; 1 when absent.
constexpr char kSensorSeed[] = "sensor_seed";
constexpr double kSeedLimit = 4294967296.0;  // 2^32: the seed is an unsigned 32-bit number

const CustomNumeric* FindKnown(const std::string& name) {
  for (const CustomNumeric& known : kCustomNumerics) {
    if (name == known.name) return &known;
  }
  return nullptr;
}

const SensorNumeric* FindSensor(const std::string& name) {
  for (const SensorNumeric& known : kSensorNumerics) {
    if (name == known.name) return &known;
  }
  return nullptr;
}

// Refuses a value outside its bound; `what` names it, e.g. "custom numeric 'beta'".
void CheckBound(const std::string& source, const std::string& what, double value, Bound bound) {
  if (!std::isfinite(value)) {
    throw InputError(source + ": " + what + " must be finite (got " + FormatNumber(value, 6) + ")");
  }
  const bool ok = bound == Bound::kPositive      ? value > 0
                  : bound == Bound::kNonNegative ? value >= 0
                                                 : value >= 0 && value < 1;
  if (!ok) {
    const char* rule = bound == Bound::kPositive      ? "> 0"
                       : bound == Bound::kNonNegative ? ">= 0"
                                                      : "in [0, 1)";
    throw InputError(source + ": " + what + " must be " + rule + " (got " + FormatNumber(value, 6) +
                     ")");
  }
}

void ReadCustomNumerics(const mjModel* m, const CylinderParts& cylinder, const std::string& source,
                        PlantParameters& p) {
  bool seen[std::size(kCustomNumerics)] = {};
  for (int i = 0; i < m->nnumeric; ++i) {
    const std::string name = m->names + m->name_numericadr[i];
    const auto [owner, parameter] = SplitPartName(name);
    if (owner != cylinder.name) continue;  // another cylinder's (FindCylinders checked its owner)
    const CustomNumeric* known = FindKnown(parameter);
    const SensorNumeric* sensor = FindSensor(parameter);
    if (known == nullptr && sensor == nullptr && parameter != kSensorSeed) {
      throw InputError(source + ": unknown custom numeric '" + name +
                       "' (not a plant parameter of docs/model.md)");
    }
    const std::string what = "custom numeric '" + name + "'";
    if (m->numeric_size[i] != 1) {
      throw InputError(source + ": " + what + " must hold one value (got " +
                       std::to_string(m->numeric_size[i]) + ")");
    }
    const double value = m->numeric_data[m->numeric_adr[i]];
    if (sensor != nullptr) {
      CheckBound(source, what, value, Bound::kNonNegative);
      p.sensor_noise.*(sensor->field) = value;
      continue;
    }
    if (known == nullptr) {  // the seed
      CheckBound(source, what, value, Bound::kNonNegative);
      if (value != std::floor(value) || value >= kSeedLimit) {
        throw InputError(source + ": " + what + " must be a whole number below 2^32 (got " +
                         FormatNumber(value, 6) + ")");
      }
      p.sensor_noise.seed = static_cast<unsigned>(value);
      continue;
    }
    CheckBound(source, what, value, known->bound);
    p.*(known->field) = value;
    seen[known - kCustomNumerics] = true;
  }
  for (const CustomNumeric& known : kCustomNumerics) {
    if (!seen[&known - kCustomNumerics]) {
      throw InputError(source + ": " + cylinder.Prefix() + "missing custom numeric '" +
                       cylinder.Part(known.name) + "' (" + known.meaning + ")");
    }
  }
}

void ReadLoad(const mjModel* m, const CylinderParts& cylinder, const std::string& source,
              PlantParameters& p) {
  const int joint = cylinder.joint;
  const std::string what =
      cylinder.Prefix() + "joint '" + std::string(m->names + m->name_jntadr[joint]) + "'";
  if (m->jnt_type[joint] != mjJNT_SLIDE) {
    throw InputError(source + ": " + what + " must be a slide joint");
  }
  if (!m->jnt_limited[joint]) {
    throw InputError(source + ": " + what + " must be limited (its range is the cylinder stroke)");
  }
  const double lower = m->jnt_range[2 * joint];
  const double upper = m->jnt_range[2 * joint + 1];
  if (!(lower < 0 && upper > 0)) {
    throw InputError(source + ": " + what + " range must contain 0 (got " + FormatNumber(lower, 6) +
                     " " + FormatNumber(upper, 6) + ")");
  }
  p.stroke = 0.5 * (upper - lower);
  p.mass = m->body_subtreemass[m->jnt_bodyid[joint]];
  p.stiffness = m->jnt_stiffness[joint];
  p.damping = m->dof_damping[m->jnt_dofadr[joint]];
  CheckBound(source,
             cylinder.Prefix() + "mass of body '" +
                 std::string(m->names + m->name_bodyadr[m->jnt_bodyid[joint]]) + "'",
             p.mass, Bound::kPositive);
  CheckBound(source, what + " stiffness", p.stiffness, Bound::kNonNegative);
  CheckBound(source, what + " damping", p.damping, Bound::kNonNegative);

  // The chambers must keep a positive volume over the whole stroke.
  if (p.volume_a0 + p.area * lower <= 0) {
    throw InputError(source + ": custom numeric '" + cylinder.Part("volume_a0") +
                     "' must exceed area * stroke (" + FormatNumber(-p.area * lower, 6) +
                     " m^3), got " + FormatNumber(p.volume_a0, 6));
  }
  if (p.volume_b0 - p.area * upper <= 0) {
    throw InputError(source + ": custom numeric '" + cylinder.Part("volume_b0") +
                     "' must exceed area * stroke (" + FormatNumber(p.area * upper, 6) +
                     " m^3), got " + FormatNumber(p.volume_b0, 6));
  }
}

// Sensor noise within the scale of what it measures (sensor_noise.h).
void CheckNoiseScale(const CylinderParts& cylinder, const std::string& source,
                     const PlantParameters& p) {
  const auto beyond = FirstNoiseBeyondScale(p.sensor_noise, p.stroke, p.supply_pressure);
  if (!beyond) return;
  throw InputError(source + ": custom numeric '" +
                   cylinder.Part(std::string("sensor_") + beyond->name) +
                   "' must be <= " + FormatNumber(beyond->limit, 6) + ", " + beyond->of + " (got " +
                   FormatNumber(beyond->value, 6) + ")");
}

}  // namespace

PlantParameters PlantParameters::FromModel(const mjModel* m, const CylinderParts& cylinder,
                                           const std::string& source) {
  PlantParameters p;
  ReadCustomNumerics(m, cylinder, source, p);
  if (p.supply_pressure <= p.tank_pressure) {
    throw InputError(source + ": custom numeric '" + cylinder.Part("supply_pressure") +
                     "' must exceed '" + cylinder.Part("tank_pressure") + "' (got " +
                     FormatNumber(p.supply_pressure, 6) +
                     " <= " + FormatNumber(p.tank_pressure, 6) + ")");
  }
  ReadLoad(m, cylinder, source, p);
  CheckNoiseScale(cylinder, source, p);
  return p;
}

}  // namespace nhms
