#pragma once
// A controller written in Python, in the loop in process: a ControlNode runs it as it runs the
// project's (control/controller.h), once per control period, with the GIL taken for the call.

#include <stdexcept>
#include <string>

#include <pybind11/pybind11.h>

#include "nhms/control/controller.h"

namespace nhms::python {

// What stops a run when the Python controller raises or returns what is not a command: the
// message names the controller and the time; the Python exception waits in error().
class PythonControllerRaised : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PythonController : public Controller {
 public:
  // update(sample) -> u | {"u": ..., "p_l_desired": ..., estimate: ...}; reset() or None.
  PythonController(std::string name, pybind11::object update, pybind11::object reset);
  ~PythonController() override;
  const std::string& name() const override { return name_; }
  void Reset() override;
  ControlOutput Update(const SensorSample& sensor, const Reference& reference) override;
  ControlOutput CountedUpdate(const SensorSample& sensor, const Reference& reference) override;
  const ControllerState& state() const override { return state_; }
  // The exception that stopped the run (with its traceback), or None. Needs the GIL.
  pybind11::object TakeError();

 private:
  [[noreturn]] void Raised(double t);      // with the Python error set
  void Read(const pybind11::handle& out);  // the command (and estimates) into state_
  std::string name_;
  pybind11::object update_, reset_, error_;
  ControllerState state_;
};

}  // namespace nhms::python
