// _nhms.Sample, the controller registry and one controller alone (control/controller_registry.h),
// for testing a user's own controller against the project's.

#include <memory>
#include <string>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/control/reference_source.h"
#include "nhms/control/scenario.h"
#include "nhms/core/controller_state_fields.h"
#include "nhms/experiment/run_limits.h"
#include "nhms/nodes/control_node.h"

#include "bindings.h"
#include "controller_input.h"

namespace py = pybind11;

namespace nhms::python {
namespace {

// One of the registry's controllers with the config it was built from.
struct StandaloneController {
  StandaloneController(const std::string& name, const std::string& config_path)
      : config(LoadControllerConfig(config_path)),
        controller(MakeController(name, config)),
        period(RunPeriodOf(config, name)) {}
  ControllerConfig config;
  std::unique_ptr<Controller> controller;
  RunPeriod period;
};

}  // namespace

py::dict ControllerStateDict(const ControllerState& s) {
  py::dict d;
  d["t"] = s.t;
  d["y_r"] = s.reference.y;
  d["dy_r"] = s.reference.dy;
  d["ddy_r"] = s.reference.ddy;
  ForEachControllerEstimate(
      [&](const char* name, const char* /*unit*/, const auto& value) { d[name] = value; }, s);
  d["p_l_desired"] = s.p_l_desired;
  d["u"] = s.u;
  d["setpoints_refused"] = s.setpoints_refused;
  return d;
}

void BindControllers(py::module_& m) {
  py::class_<ControllerInput>(m, "Sample", R"(What a controller gets once per control period.

The sensor sample at t (SI: s, m, m/s, Pa gauge) and the filtered reference tracked at t with
its derivatives (m, m/s, m/s^2, ...; docs/control.md "Reference").)")
      .def(py::init([](double t, double y, double v, double p_a, double p_b, double y_r,
                       double dy_r, double ddy_r, double d3y_r, double d4y_r, double d5y_r) {
             ControllerInput in;
             in.sensor = {t, y, v, p_a, p_b};
             in.reference.y = y_r;
             in.reference.dy = dy_r;
             in.reference.ddy = ddy_r;
             in.reference.higher = {d3y_r, d4y_r, d5y_r};
             return in;
           }),
           py::arg("t") = 0.0, py::arg("y") = 0.0, py::arg("v") = 0.0, py::arg("p_a") = 0.0,
           py::arg("p_b") = 0.0, py::arg("y_r") = 0.0, py::arg("dy_r") = 0.0,
           py::arg("ddy_r") = 0.0, py::arg("d3y_r") = 0.0, py::arg("d4y_r") = 0.0,
           py::arg("d5y_r") = 0.0)
      .def_property_readonly(
          "t", [](const ControllerInput& s) { return s.sensor.t; }, "s")
      .def_property_readonly(
          "y", [](const ControllerInput& s) { return s.sensor.y; }, "load position, m")
      .def_property_readonly(
          "v", [](const ControllerInput& s) { return s.sensor.v; }, "load velocity, m/s")
      .def_property_readonly(
          "p_a", [](const ControllerInput& s) { return s.sensor.p_a; },
          "chamber A pressure (gauge), Pa")
      .def_property_readonly(
          "p_b", [](const ControllerInput& s) { return s.sensor.p_b; },
          "chamber B pressure (gauge), Pa")
      .def_property_readonly(
          "p_l", [](const ControllerInput& s) { return s.sensor.load_pressure(); },
          "load pressure p_a - p_b, Pa")
      .def_property_readonly(
          "y_r", [](const ControllerInput& s) { return s.reference.y; }, "reference position, m")
      .def_property_readonly(
          "dy_r", [](const ControllerInput& s) { return s.reference.dy; },
          "reference velocity, m/s")
      .def_property_readonly(
          "ddy_r", [](const ControllerInput& s) { return s.reference.ddy; },
          "reference acceleration, m/s^2")
      .def_property_readonly(
          "d3y_r", [](const ControllerInput& s) { return s.reference.higher[0]; },
          "third derivative of the reference, m/s^3")
      .def_property_readonly(
          "d4y_r", [](const ControllerInput& s) { return s.reference.higher[1]; },
          "fourth derivative of the reference, m/s^4")
      .def_property_readonly(
          "d5y_r", [](const ControllerInput& s) { return s.reference.higher[2]; },
          "fifth derivative of the reference, m/s^5")
      .def_property_readonly(
          "e", [](const ControllerInput& s) { return s.sensor.y - s.reference.y; },
          "tracking error y - y_r, m")
      .def("__repr__", [](const ControllerInput& s) {
        return "Sample(t=" + std::to_string(s.sensor.t) + ", y=" + std::to_string(s.sensor.y) +
               ", y_r=" + std::to_string(s.reference.y) + ")";
      });

  m.def(
      "control_period",
      [](const std::string& config_path) { return LoadControllerConfig(config_path).period; },
      py::arg("config"));
  m.def(
      "setpoint_limit",
      [](const std::string& config_path) {
        return LoadControllerConfig(config_path).setpoint.limit();
      },
      py::arg("config"));
  m.def(
      "controllers",
      [](const std::string& config_path) {
        const ControllerConfig config = LoadControllerConfig(config_path);
        py::list out;
        for (const std::string& name : ControllerNames()) {
          const ControllerSpec& spec = FindController(name);
          const RunPeriod period = RunPeriodOf(config, name);
          py::dict d;
          d["name"] = name;
          d["period"] = period.period_s;
          d["period_key"] = period.key;
          d["config_section"] = spec.config_section;
          d["sends_desired_pressure"] = spec.sends_desired_pressure;
          out.append(d);
        }
        return out;
      },
      py::arg("config"));

  // The reference a controller node tracks (control/reference_source.h), for the Gymnasium
  // environment, which runs no controller node of its own.
  py::class_<ReferenceSource>(m, "ReferenceSource", "a scenario through the Bessel filter")
      .def(py::init([](const std::string& scenario, const std::string& config_path) {
             const ControllerConfig config = LoadControllerConfig(config_path);
             return std::make_unique<ReferenceSource>(
                 MakeScenario(scenario, ScenarioLimitsOf(config)), config.period,
                 config.bessel_cutoff);
           }),
           py::arg("scenario"), py::arg("config"))
      .def("current",
           [](const ReferenceSource& r) {
             const Reference x = r.current();
             return std::make_tuple(x.y, x.dy, x.ddy, x.higher[0], x.higher[1], x.higher[2]);
           })
      .def("advance", &ReferenceSource::Advance, py::arg("t"))
      .def("reset", &ReferenceSource::Reset)
      .def_property_readonly("duration",
                             [](const ReferenceSource& r) { return r.scenario().duration(); });

  py::class_<StandaloneController>(m, "Controller", "one controller of the registry")
      .def(py::init<const std::string&, const std::string&>(), py::arg("name"), py::arg("config"))
      .def_property_readonly("name",
                             [](const StandaloneController& c) { return c.controller->name(); })
      .def_property_readonly("period",
                             [](const StandaloneController& c) { return c.period.period_s; })
      .def("reset", [](StandaloneController& c) { c.controller->Reset(); })
      .def("bypass_inner_loop", [](StandaloneController& c) { c.controller->BypassInnerLoop(); })
      .def(
          "update",
          [](StandaloneController& c, const ControllerInput& in) {
            const ControlOutput out = c.controller->Update(in.sensor, in.reference);
            return std::make_tuple(out.u, out.p_l_desired);
          },
          py::arg("sample"))
      .def("state", [](const StandaloneController& c) {
        return ControllerStateDict(c.controller->state());
      });
}

}  // namespace nhms::python
