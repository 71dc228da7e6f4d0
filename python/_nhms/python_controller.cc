#include "python_controller.h"

#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include <pybind11/stl.h>

#include "nhms/core/controller_state_fields.h"
#include "nhms/core/message_text.h"

#include "controller_input.h"

namespace py = pybind11;

namespace nhms::python {

PythonController::PythonController(std::string name, py::object update, py::object reset)
    : name_(std::move(name)), update_(std::move(update)), reset_(std::move(reset)) {}

PythonController::~PythonController() {
  py::gil_scoped_acquire gil;
  update_ = py::object();
  reset_ = py::object();
  error_ = py::object();
}

void PythonController::Reset() {
  state_ = ControllerState{};
  if (reset_.is_none()) return;
  py::gil_scoped_acquire gil;
  try {
    reset_();
  } catch (py::error_already_set& error) {
    error_ = error.value();
    if (error.trace()) PyException_SetTraceback(error_.ptr(), error.trace().ptr());
    throw PythonControllerRaised("controller " + name_ + " raised in reset(): " + error.what());
  }
}

void PythonController::Read(const py::handle& out) {
  if (PyFloat_Check(out.ptr()) || PyLong_Check(out.ptr())) {
    state_.u = out.cast<double>();
    return;
  }
  if (!PyDict_Check(out.ptr())) {
    throw py::type_error(
        "a controller returns u (a float, V) or a dict with 'u' and optionally "
        "'p_l_desired' and its estimates; got " +
        std::string(py::str(py::type::handle_of(out).attr("__name__"))));
  }
  const py::dict d = py::reinterpret_borrow<py::dict>(out);
  int known = 0;
  if (!d.contains("u")) throw py::key_error("a controller's dict has no 'u'");
  state_.u = d["u"].cast<double>();
  ++known;
  if (d.contains("p_l_desired")) {
    state_.p_l_desired = d["p_l_desired"].cast<double>();
    ++known;
  }
  // Estimates only where the dict has more: each lookup builds a Python string, every period.
  if (known < static_cast<int>(d.size())) {
    ForEachControllerEstimate(
        [&](const char* name, const char* /*unit*/, auto& value) {
          if (!d.contains(name)) return;
          value = d[name].template cast<std::remove_reference_t<decltype(value)>>();
          ++known;
        },
        state_);
  }
  if (known != static_cast<int>(d.size())) {
    std::string names = "u, p_l_desired";
    ForEachControllerEstimate([&](const char* name, const char* /*unit*/,
                                  const auto&) { names += std::string(", ") + name; },
                              state_);
    throw py::key_error("a controller's dict has keys other than " + names);
  }
}

ControlOutput PythonController::Update(const SensorSample& sensor, const Reference& reference) {
  py::gil_scoped_acquire gil;
  ControllerState previous = state_;
  state_ = ControllerState{};
  state_.t = sensor.t;
  state_.reference = reference;
  state_.z1 = sensor.y - reference.y;
  try {
    Read(update_(ControllerInput{sensor, reference}));
  } catch (py::error_already_set& error) {
    error_ = error.value();
    if (error.trace()) PyException_SetTraceback(error_.ptr(), error.trace().ptr());
    state_ = previous;
    Raised(sensor.t);
  } catch (const py::builtin_exception& error) {  // what Read refuses, a cast that fails
    // Raised as Python raises it, so the run's fault has a Python cause like any other.
    error.set_error();
    py::error_already_set python_error;
    error_ = python_error.value();
    state_ = previous;
    Raised(sensor.t);
  }
  return {state_.u, state_.p_l_desired};
}

ControlOutput PythonController::CountedUpdate(const SensorSample& sensor,
                                              const Reference& reference) {
  return Update(sensor, reference);  // Python's operations are not counted
}

void PythonController::Raised(double t) {
  const py::handle type = py::type::handle_of(error_);
  throw PythonControllerRaised("controller " + name_ + " raised at t=" + FormatNumber(t) +
                               " s: " + std::string(py::str(type.attr("__name__"))) + ": " +
                               std::string(py::str(error_)));
}

py::object PythonController::TakeError() {
  py::object error = std::move(error_);
  error_ = py::object();
  return error ? error : py::none();
}

}  // namespace nhms::python
