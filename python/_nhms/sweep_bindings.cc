// _nhms's sweeps: nhms-sweep's plan, its local engine (threads) and one run of a case (what a Dask
// task runs, `nhms-sweep --run-case`), runs and rows as the JSON nhms-sweep reads and writes.
// The GIL is released while runs run, so Python's threads and Dask's workers run beside them.

#include <string>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "nhms/control/controller_config.h"
#include "nhms/sweep/local_engine.h"
#include "nhms/sweep/sweep_plan.h"
#include "nhms/sweep/sweep_row.h"
#include "nhms/sweep/sweep_run.h"
#include "nhms/sweep/sweep_spec.h"

#include "bindings.h"

namespace py = pybind11;

namespace nhms::python {
namespace {

// The runs of a spec (YAML text; `source` names it in messages) as JSON, and the controller
// config they use.
std::pair<std::vector<std::string>, std::string> Plan(const SweepSpec& spec, double duration_s) {
  std::vector<std::string> runs;
  for (const SweepRun& run : PlanRuns(spec, duration_s)) runs.push_back(ToJson(run).dump());
  return {runs, spec.controller_config_path};
}

std::vector<std::string> RunLocal(const std::vector<std::string>& runs_json,
                                  const std::string& config_path, int jobs) {
  std::vector<SweepRun> runs;
  for (const std::string& json : runs_json) runs.push_back(SweepRunFromJson(json, "sweep run"));
  std::vector<std::string> rows;
  py::gil_scoped_release release;
  const ControllerConfig config = LoadControllerConfig(config_path);
  for (const SweepRow& row : RunLocally(runs, config, jobs)) rows.push_back(ToJson(row).dump());
  return rows;
}

std::string RunCase(const std::string& run_json) {
  const SweepRun run = SweepRunFromJson(run_json, "sweep run");
  py::gil_scoped_release release;
  const ControllerConfig config = LoadControllerConfig(run.controller_config_path);
  return ToJson(RunSweepRun(run, config)).dump();
}

}  // namespace

void BindSweeps(py::module_& m) {
  m.def(
      "plan_sweep_text",
      [](const std::string& yaml_text, const std::string& source, double duration_s) {
        return Plan(ParseSweepSpec(yaml_text, source), duration_s);
      },
      py::arg("yaml_text"), py::arg("source"), py::arg("duration"));
  m.def(
      "plan_sweep_file",
      [](const std::string& path, double duration_s) {
        return Plan(LoadSweepSpec(path), duration_s);
      },
      py::arg("path"), py::arg("duration"));
  m.def("run_sweep_local", &RunLocal, py::arg("runs"), py::arg("config"), py::arg("jobs"));
  m.def("run_sweep_case", &RunCase, py::arg("run"));
  m.def(
      "sweep_csv",
      [](const std::vector<std::string>& rows_json) {
        std::vector<SweepRow> rows;
        for (const std::string& json : rows_json) {
          rows.push_back(SweepRowFromJson(nlohmann::ordered_json::parse(json), "sweep row"));
        }
        const std::vector<std::string> labels = WindowLabels(rows);
        std::string csv = rows.empty() ? "" : CsvHeader(rows.front(), labels);
        for (const SweepRow& row : rows) csv += CsvLine(row, labels);
        return csv;
      },
      py::arg("rows"));
}

}  // namespace nhms::python
