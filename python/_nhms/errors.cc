#include "errors.h"

#include "nhms/core/plant_state_fields.h"

namespace py = pybind11;

namespace nhms::python {

PlantFault::PlantFault(const std::string& what, const Plant& plant, py::object cause_)
    : RuntimeFault(what), t(plant.time()), cause(std::move(cause_)) {
  for (int i = 0; i < plant.cylinders(); ++i) {
    states.emplace_back(plant.cylinder_name(i), plant.Truth(i));
  }
}

py::dict StateDict(const PlantState& s) {
  py::dict d;
  d["t"] = s.t;
  ForEachPlantStateQuantity([&d](const char* name, double x) { d[name] = x; }, s);
  return d;
}

namespace {

void RaiseRunFault(const std::string& what, py::object t, py::object state, py::object cause) {
  const py::object run_fault = py::module_::import("nhms._errors").attr("RunFault");
  py::object error = run_fault(what, t, state);
  if (cause) PyException_SetCause(error.ptr(), cause.release().ptr());  // steals the reference
  PyErr_SetObject(run_fault.ptr(), error.ptr());
}

}  // namespace

void RegisterErrors() {
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const PlantFault& fault) {
      // One cylinder: its state; several: each by its name.
      py::object state;
      if (fault.states.size() == 1) {
        state = StateDict(fault.states.front().second);
      } else {
        py::dict by_name;
        for (const auto& [name, s] : fault.states) by_name[py::str(name)] = StateDict(s);
        state = by_name;
      }
      RaiseRunFault(fault.what(), py::float_(fault.t), state, fault.cause);
    } catch (const RuntimeFault& fault) {
      RaiseRunFault(fault.what(), py::none(), py::none(), py::object());
    } catch (const InputError& error) {
      const py::object input_error = py::module_::import("nhms._errors").attr("InputError");
      PyErr_SetString(input_error.ptr(), error.what());
    }
  });
}

}  // namespace nhms::python
