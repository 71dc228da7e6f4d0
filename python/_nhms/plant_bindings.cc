// _nhms.Plant: the library's Plant (plant/plant.h) as it is, one call per member; the package's
// nhms.Plant (python/nhms/_plant.py) adds the control period, names and arrays.

#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "nhms/experiment/open_loop_experiment.h"
#include "nhms/experiment/voltage_schedule.h"
#include "nhms/plant/plant.h"
#include "nhms/plant/plant_overrides.h"

#include "bindings.h"
#include "errors.h"

namespace py = pybind11;

namespace nhms::python {
namespace {

// (name, "factor" | "value", amount), as a sweep spec's `set` gives them.
using OverrideTuple = std::tuple<std::string, std::string, double>;

PlantOverrides ToOverrides(const std::vector<OverrideTuple>& given) {
  PlantOverrides overrides;
  for (const auto& [name, kind, amount] : given) {
    if (kind != "factor" && kind != "value") {
      throw InputError("override " + name + ": give {'factor': x} or {'value': x} (got '" + kind +
                       "')");
    }
    overrides.push_back(
        {name,
         kind == "factor" ? ParameterOverride::Kind::kFactor : ParameterOverride::Kind::kValue,
         amount});
  }
  return overrides;
}

// (name, value, unit) of each parameter of docs/model.md, SI.
std::vector<std::tuple<std::string, double, std::string>> ParameterList(const PlantParameters& p) {
  return {{"mass", p.mass, "kg"},
          {"stiffness", p.stiffness, "N/m"},
          {"damping", p.damping, "N s/m"},
          {"stroke", p.stroke, "m"},
          {"area", p.area, "m^2"},
          {"volume_a0", p.volume_a0, "m^3"},
          {"volume_b0", p.volume_b0, "m^3"},
          {"bulk_modulus", p.bulk_modulus, "Pa"},
          {"leakage", p.leakage, "m^3/(s Pa)"},
          {"u_max", p.u_max, "V"},
          {"spool_omega", p.spool_omega, "rad/s"},
          {"spool_zeta", p.spool_zeta, "1"},
          {"overlap", p.overlap, "1"},
          {"flow_gain", p.flow_gain, "m^3/(s sqrt(Pa))"},
          {"supply_pressure", p.supply_pressure, "Pa"},
          {"tank_pressure", p.tank_pressure, "Pa"},
          {"transition_pressure", p.transition_pressure, "Pa"},
          {"sigma0", p.sigma0, "N/m"},
          {"sigma1", p.sigma1, "N s/m"},
          {"sigma2", p.sigma2, "N s/m"},
          {"f_coulomb", p.f_coulomb, "N"},
          {"f_static", p.f_static, "N"},
          {"v_stribeck", p.v_stribeck, "m/s"},
          {"sensor_position_std", p.sensor_noise.position_std, "m"},
          {"sensor_velocity_std", p.sensor_noise.velocity_std, "m/s"},
          {"sensor_pressure_std", p.sensor_noise.pressure_std, "Pa"},
          {"sensor_position_quantum", p.sensor_noise.position_quantum, "m"},
          {"sensor_velocity_quantum", p.sensor_noise.velocity_quantum, "m/s"},
          {"sensor_pressure_quantum", p.sensor_noise.pressure_quantum, "Pa"}};
}

int CheckedCylinder(const Plant& plant, int cylinder) {
  if (cylinder < 0 || cylinder >= plant.cylinders()) {
    throw InputError(plant.source() + ": no cylinder " + std::to_string(cylinder) + " (it has " +
                     std::to_string(plant.cylinders()) + ")");
  }
  return cylinder;
}

// The open-loop experiment of nhms-sim --open-loop on a schedule given as CSV text; its output
// CSV. The GIL is released while the plant runs.
std::string OpenLoop(Plant& plant, const std::string& schedule_csv, double rate_hz,
                     double duration_s) {
  std::istringstream in(schedule_csv);
  const VoltageSchedule schedule =
      VoltageSchedule::FromCsv(in, "simulate_open_loop", VoltageColumns(plant));
  OpenLoopOptions options;
  options.rate_hz = rate_hz;
  options.duration_s = duration_s;
  std::ostringstream out;
  {
    py::gil_scoped_release release;
    WithPlantFaults(plant, [&] { RunOpenLoopExperiment(plant, schedule, options, out); });
  }
  return out.str();
}

}  // namespace

void BindPlant(py::module_& m) {
  py::class_<Plant, std::unique_ptr<Plant>>(m, "Plant", "plant/plant.h's Plant")
      .def(py::init([](const std::string& model, const std::vector<OverrideTuple>& overrides) {
             return Plant::FromFile(model, ToOverrides(overrides));
           }),
           py::arg("model"), py::arg("overrides"))
      .def("reset", &Plant::Reset)
      .def("set_state", [](Plant& p, const PlantState& s) { p.SetState(s); })
      .def(
          "advance_voltage",
          [](Plant& p, double u, double duration) {
            py::gil_scoped_release release;
            WithPlantFaults(p, [&] { p.AdvanceVoltage(u, duration); });
          },
          py::arg("u"), py::arg("duration"))
      .def(
          "advance_voltages",
          [](Plant& p, const std::vector<double>& u, double duration) {
            py::gil_scoped_release release;
            WithPlantFaults(p, [&] { p.AdvanceVoltages(u, duration); });
          },
          py::arg("u"), py::arg("duration"))
      .def(
          "advance_load_pressure",
          [](Plant& p, double p_l, double duration) {
            py::gil_scoped_release release;
            WithPlantFaults(p, [&] { p.AdvanceLoadPressure(p_l, duration); });
          },
          py::arg("p_l"), py::arg("duration"))
      .def("sense",
           [](Plant& p) {
             const SensorSample s = p.Sense();
             return std::make_tuple(s.t, s.y, s.v, s.p_a, s.p_b);
           })
      .def(
          "truth", [](const Plant& p, int i) { return StateDict(p.Truth(CheckedCylinder(p, i))); },
          py::arg("cylinder"))
      .def(
          "parameters",
          [](const Plant& p, int i) { return ParameterList(p.parameters(CheckedCylinder(p, i))); },
          py::arg("cylinder"))
      .def_property_readonly("cylinders", &Plant::cylinders)
      .def("cylinder_name",
           [](const Plant& p, int i) { return p.cylinder_name(CheckedCylinder(p, i)); })
      .def_property_readonly("timestep", &Plant::timestep)
      .def_property_readonly("time", &Plant::time)
      .def_property_readonly("source", &Plant::source)
      .def("voltage_columns", [](const Plant& p) { return VoltageColumns(p); })
      .def("open_loop", &OpenLoop, py::arg("schedule_csv"), py::arg("rate_hz"),
           py::arg("duration"));

  py::class_<PlantState>(m, "PlantState", "core/signals.h's PlantState, SI")
      .def(py::init<>())
      .def_readwrite("t", &PlantState::t)
      .def_readwrite("y", &PlantState::y)
      .def_readwrite("v", &PlantState::v)
      .def_readwrite("z", &PlantState::z)
      .def_readwrite("x_v", &PlantState::x_v)
      .def_readwrite("w_v", &PlantState::w_v)
      .def_readwrite("p_a", &PlantState::p_a)
      .def_readwrite("p_b", &PlantState::p_b);
}

}  // namespace nhms::python
