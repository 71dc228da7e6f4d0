#include "nhms/fmu/fmu_variables.h"

#include <stdexcept>

#include "nhms/plant/cylinder_parts.h"
#include "nhms/plant/model_names.h"
#include "nhms/plant/plant_overrides.h"

namespace nhms {
namespace {

struct ParameterMeaning {
  const char* name;
  const char* unit;
  const char* description;
};

// docs/model.md's parameters (plant_parameters.cc reads them and refuses any below 0), with their
// units.
constexpr ParameterMeaning kParameters[] = {
    {"area", "m2", "A, piston area (both sides)"},
    {"volume_a0", "m3", "V_A0, chamber A volume at y = 0"},
    {"volume_b0", "m3", "V_B0, chamber B volume at y = 0"},
    {"bulk_modulus", "Pa", "beta, effective bulk modulus of the oil"},
    {"leakage", "m3/(s.Pa)", "C_l, internal leakage coefficient"},
    {"u_max", "V", "u_max, valve input saturation"},
    {"spool_omega", "rad/s", "w_sp, spool natural frequency"},
    {"spool_zeta", "", "zeta_sp, spool damping ratio"},
    {"overlap", "", "x_ov, spool overlap, fraction of the stroke, in [0, 1)"},
    {"flow_gain", "m3/(s.Pa0.5)", "K_v, valve flow gain"},
    {"supply_pressure", "Pa", "p_S, supply pressure (gauge)"},
    {"tank_pressure", "Pa", "p_T, tank pressure (gauge), below p_S"},
    {"transition_pressure", "Pa", "p_tr, laminar-turbulent transition pressure"},
    {"sigma0", "N/m", "sigma_0, LuGre bristle stiffness"},
    {"sigma1", "N.s/m", "sigma_1, LuGre bristle damping"},
    {"sigma2", "N.s/m", "sigma_2, viscous friction"},
    {"f_coulomb", "N", "F_c, Coulomb friction"},
    {"f_static", "N", "F_s, static friction"},
    {"v_stribeck", "m/s", "v_s, Stribeck velocity"},
    {kMassParameter, "kg", "M, mass of the load's body (bodies it carries add theirs)"},
    {kStiffnessParameter, "N/m", "k, spring stiffness of the load's joint"},
    {kDampingParameter, "N.s/m", "d, viscous damping of the load's joint"},
};

const ParameterMeaning& MeaningOf(const std::string& parameter) {
  for (const ParameterMeaning& meaning : kParameters) {
    if (parameter == meaning.name) return meaning;
  }
  // The plant refuses any custom numeric docs/model.md does not define.
  throw std::logic_error("FmuVariables: no unit known for parameter '" + parameter + "'");
}

bool IsSensorNumeric(const std::string& parameter) { return parameter.rfind("sensor_", 0) == 0; }

}  // namespace

std::vector<FmuVariable> FmuVariables(const Plant& plant) {
  using C = FmuVariable::Causality;
  using Q = FmuVariable::Quantity;
  std::vector<FmuVariable> variables;
  const auto add = [&variables](std::string name, C causality, Q quantity, int cylinder,
                                std::string unit, std::string description, double start = 0) {
    const auto reference = static_cast<unsigned>(variables.size());
    variables.push_back({std::move(name), reference, causality, quantity, cylinder, std::move(unit),
                         std::move(description), start});
  };
  const mjModel* m = plant.model();
  for (int c = 0; c < plant.cylinders(); ++c) {
    const std::string& n = plant.cylinder_name(c);
    const std::string of = n.empty() ? "" : " of cylinder " + n;
    add(PartName(n, "u"), C::kInput, Q::kVoltage, c, "V",
        "valve voltage" + of + ", held over each step (saturates at u_max)");
    add(PartName(n, "f_ext"), C::kInput, Q::kExternalForce, c, "N",
        "external force on the load" + of + ", along +y, held over each step");
  }
  for (int c = 0; c < plant.cylinders(); ++c) {
    const std::string& n = plant.cylinder_name(c);
    const std::string of = n.empty() ? "" : " of cylinder " + n;
    add(PartName(n, "y"), C::kOutput, Q::kY, c, "m", "load position" + of);
    add(PartName(n, "v"), C::kOutput, Q::kV, c, "m/s", "load velocity" + of);
    add(PartName(n, "p_a"), C::kOutput, Q::kPressureA, c, "Pa", "chamber A pressure (gauge)" + of);
    add(PartName(n, "p_b"), C::kOutput, Q::kPressureB, c, "Pa", "chamber B pressure (gauge)" + of);
    add(PartName(n, "p_l"), C::kOutput, Q::kLoadPressure, c, "Pa", "load pressure p_A - p_B" + of);
    add(PartName(n, "x_v"), C::kOutput, Q::kSpoolPosition, c, "",
        "spool position" + of + ", normalised to its stroke");
  }
  for (int c = 0; c < plant.cylinders(); ++c) {
    const std::string& n = plant.cylinder_name(c);
    std::vector<std::string> names;
    for (int i = 0; i < m->nnumeric; ++i) {
      const auto [owner, parameter] = SplitPartName(m->names + m->name_numericadr[i]);
      if (owner == n && !IsSensorNumeric(parameter)) names.push_back(parameter);
    }
    for (const char* load : {kMassParameter, kStiffnessParameter, kDampingParameter}) {
      names.emplace_back(load);
    }
    for (const std::string& parameter : names) {
      const ParameterMeaning& meaning = MeaningOf(parameter);
      const std::string name = PartName(n, parameter);
      add(name, C::kParameter, Q::kParameter, c, meaning.unit,
          meaning.description + std::string(n.empty() ? "" : " (cylinder " + n + ")"),
          ModelParameter(m, name, plant.source()));
    }
  }
  return variables;
}

}  // namespace nhms
