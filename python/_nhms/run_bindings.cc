// _nhms.run: the in-process runs of `nhms-run --transport inproc` (apps/nhms_run.cc) with the same
// library calls in the same order, so the summary's JSON (figures/run_summary.h's ToJson) and the
// traces are those of nhms-run bit for bit; and a controller written in Python in the loop.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "nhms/control/config_overrides.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/control/scenario.h"
#include "nhms/core/controller_state_fields.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/experiment/run_limits.h"
#include "nhms/figures/run_report.h"
#include "nhms/figures/run_summary.h"
#include "nhms/figures/trace_csv.h"
#include "nhms/nodes/control_node.h"
#include "nhms/plant/plant.h"

#include "bindings.h"
#include "errors.h"
#include "python_controller.h"

namespace py = pybind11;

namespace nhms::python {
namespace {

struct RunRequest {
  std::string scenario;                  // as nhms-run --scenario takes it
  std::string scenario_label;            // the JSON's "scenario"
  std::vector<std::string> controllers;  // names, "all"; empty with a Python controller
  py::object python_controller;          // None, or (name, update, reset)
  std::string model;
  std::string config;
  std::vector<std::string> overrides;  // KEY=VALUE, as nhms-run --set takes them
  std::optional<double> duration_s;    // none: the scenario's
  std::optional<std::string> windows;
  bool ideal_inner_loop = false;
};

struct RunOutput {
  std::string scenario_label;
  std::vector<std::string> overrides;
  std::vector<RunTrace> traces;
  std::vector<RunSummary> summaries;
};

// nhms-run's expansion of --controller: "all" is every registered controller (with an ideal inner
// loop, those that send a desired pressure); naming one without a pressure loop is refused.
std::vector<std::string> ExpandControllers(const std::vector<std::string>& requested,
                                           bool ideal_inner_loop) {
  std::vector<std::string> names;
  for (const std::string& name : requested.empty() ? std::vector<std::string>{"all"} : requested) {
    if (name != "all") {
      if (ideal_inner_loop && !FindController(name).sends_desired_pressure) {
        throw InputError("--controller " + name +
                         ": sends no desired pressure, so it has "
                         "no pressure loop to make ideal (--ideal-inner-loop)");
      }
      names.push_back(name);
      continue;
    }
    for (const std::string& n : ControllerNames()) {
      if (!ideal_inner_loop || FindController(n).sends_desired_pressure) names.push_back(n);
    }
  }
  return names;
}

RunOutput Run(const RunRequest& request) {
  const bool in_python = !request.python_controller.is_none();
  const ControllerConfig config = LoadControllerConfig(
      request.config.empty() ? DefaultControllerConfigPath() : request.config, request.overrides);
  const auto scenario = MakeScenario(request.scenario, ScenarioLimitsOf(config));
  const double duration = request.duration_s ? *request.duration_s : scenario->duration();
  if (duration <= 0 && !request.duration_s) {
    throw InputError("--scenario " + request.scenario + " is open-ended: give --duration");
  }
  const std::vector<TimeWindow> windows =
      WindowsOfRun(scenario->own_windows(), request.windows, duration, "--windows");
  // A Python controller runs at control_period, as a controller from outside the project does.
  const std::vector<std::string> names =
      in_python ? std::vector<std::string>{""}
                : ExpandControllers(request.controllers, request.ideal_inner_loop);
  std::vector<RunPeriod> periods;
  for (const std::string& name : names) {
    periods.push_back(RunPeriodOf(config, name));
    RequireRunDuration("--duration", duration, periods.back().period_s, config.source);
  }
  const std::unique_ptr<Plant> plant = Plant::FromFile(request.model);
  CheckRunsAgainstModel(config, periods, request.scenario, *plant);

  RunOutput output;
  output.scenario_label = request.scenario_label;
  output.overrides = request.overrides;
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::unique_ptr<ControlNode> node;
    PythonController* python = nullptr;
    if (in_python) {
      const py::tuple given = request.python_controller.cast<py::tuple>();
      auto controller = std::make_unique<PythonController>(
          given[0].cast<std::string>(), py::reinterpret_borrow<py::object>(given[1]),
          py::reinterpret_borrow<py::object>(given[2]));
      python = controller.get();
      node = std::make_unique<ControlNode>(MakeScenario(request.scenario, ScenarioLimitsOf(config)),
                                           std::move(controller), periods[i].period_s,
                                           config.bessel_cutoff);
    } else {
      node = MakeControlNode(names[i], request.scenario, config);
    }
    ClosedLoopOptions loop;
    loop.duration_s = duration;
    loop.ideal_inner_loop = request.ideal_inner_loop;
    try {
      py::gil_scoped_release release;
      output.traces.push_back(RunClosedLoop(*plant, *node, loop));
    } catch (const PythonControllerRaised& raised) {
      throw PlantFault(raised.what(), *plant, python->TakeError());
    } catch (const PlantFault&) {
      throw;
    } catch (const RuntimeFault& fault) {
      throw PlantFault(fault.what(), *plant);
    }
    output.summaries.push_back(
        Summarize(output.traces.back(), output.traces.back().u_max, windows));
  }
  return output;
}

// A new NumPy array of n elements of `dtype` and where its elements are. Made by numpy.empty and
// written through the buffer protocol, not pybind11's numpy.h, whose 2.10 reads NumPy 1's struct
// layout: under NumPy 2 (fmpy's, in .venv) its arrays came out with a zero stride.
template <class T>
py::object NewArray(py::ssize_t n, const char* dtype, T** data) {
  py::object a = py::module_::import("numpy").attr("empty")(n, py::arg("dtype") = dtype);
  *data = static_cast<T*>(py::buffer(a).request(/*writable=*/true).ptr);
  return a;
}

// The trace's columns as nhms-run --csv names them, one array each (SI).
py::dict TraceColumns(const RunTrace& trace) {
  const py::ssize_t n = static_cast<py::ssize_t>(trace.samples.size());
  py::dict columns;
  const auto column = [&](const char* name, auto value_of) {
    double* data = nullptr;
    columns[name] = NewArray(n, "float64", &data);
    for (py::ssize_t k = 0; k < n; ++k) data[k] = value_of(trace.samples[k]);
  };
  column("t", [](const TraceSample& s) { return s.sensor.t; });
  column("y_r", [](const TraceSample& s) { return s.controller.reference.y; });
  column("dy_r", [](const TraceSample& s) { return s.controller.reference.dy; });
  column("ddy_r", [](const TraceSample& s) { return s.controller.reference.ddy; });
  column("y", [](const TraceSample& s) { return s.sensor.y; });
  column("v", [](const TraceSample& s) { return s.sensor.v; });
  column("p_a", [](const TraceSample& s) { return s.sensor.p_a; });
  column("p_b", [](const TraceSample& s) { return s.sensor.p_b; });
  column("p_l", [](const TraceSample& s) { return s.sensor.load_pressure(); });
  column("p_l_desired", [](const TraceSample& s) { return s.controller.p_l_desired; });
  column("u", [](const TraceSample& s) { return s.controller.u; });
  column("error", [](const TraceSample& s) { return s.tracking_error(); });
  // The estimates in their list's order; an array one column per element, NAME_0, NAME_1, ...
  std::vector<double*> estimates;
  const auto add_estimate = [&](const std::string& name) {
    double* data = nullptr;
    columns[py::str(name)] = NewArray(n, "float64", &data);
    estimates.push_back(data);
  };
  const ControllerState shape{};
  ForEachControllerEstimate(
      [&](const char* name, const char* /*unit*/, const auto& value) {
        if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) {
          add_estimate(name);
        } else {
          for (std::size_t e = 0; e < value.size(); ++e)
            add_estimate(name + ("_" + std::to_string(e)));
        }
      },
      shape);
  for (py::ssize_t k = 0; k < n; ++k) {
    std::size_t c = 0;
    ForEachControllerEstimate(
        [&](const char* /*name*/, const char* /*unit*/, const auto& value) {
          if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) {
            estimates[c++][k] = value;
          } else {
            for (const double x : value) estimates[c++][k] = x;
          }
        },
        trace.samples[k].controller);
  }
  std::int64_t* refused = nullptr;
  columns["setpoints_refused"] = NewArray(n, "int64", &refused);
  for (py::ssize_t k = 0; k < n; ++k) refused[k] = trace.samples[k].controller.setpoints_refused;
  return columns;
}

}  // namespace

void BindRuns(py::module_& m) {
  py::class_<RunOutput>(m, "RunOutput", "the traces and summaries of one call of run()")
      .def("json",
           [](const RunOutput& o) {
             nlohmann::ordered_json summary = ToJson(o.scenario_label, o.summaries);
             summary["set"] = o.overrides;  // as nhms-run --json says what --set changed
             return summary.dump();
           })
      .def("table", [](const RunOutput& o) { return FormatSummaryTable(o.summaries); })
      .def_property_readonly("size", [](const RunOutput& o) { return o.traces.size(); })
      .def("controller",
           [](const RunOutput& o, std::size_t i) { return o.traces.at(i).controller; })
      .def("trace", [](const RunOutput& o, std::size_t i) { return TraceColumns(o.traces.at(i)); })
      .def(
          "write_csv",
          [](const RunOutput& o, const std::string& path) { WriteTraceCsv(path, o.traces); },
          py::arg("path"));

  m.def(
      "run",
      [](const std::string& scenario, const std::string& scenario_label,
         const std::vector<std::string>& controllers, py::object python_controller,
         const std::string& model, const std::string& config,
         const std::vector<std::string>& overrides, std::optional<double> duration,
         std::optional<std::string> windows, bool ideal_inner_loop) {
        RunRequest request;
        request.scenario = scenario;
        request.scenario_label = scenario_label;
        request.controllers = controllers;
        request.python_controller = std::move(python_controller);
        request.model = model;
        request.config = config;
        request.overrides = overrides;
        request.duration_s = duration;
        request.windows = windows;
        request.ideal_inner_loop = ideal_inner_loop;
        return Run(request);
      },
      py::arg("scenario"), py::arg("scenario_label"), py::arg("controllers"),
      py::arg("python_controller"), py::arg("model"), py::arg("config"), py::arg("overrides"),
      py::arg("duration"), py::arg("windows"), py::arg("ideal_inner_loop"));
}

}  // namespace nhms::python
