#pragma once
// How the library's two failures reach Python (docs/python.md "Errors"): InputError as
// nhms.InputError (a ValueError, the programs' one-line message), a run-time fault as
// nhms.RunFault with the time and the last finite state of the plant.

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>

#include "nhms/core/errors.h"
#include "nhms/core/signals.h"
#include "nhms/plant/plant.h"

namespace nhms::python {

// A RuntimeFault with what the plant was left in: its time and each cylinder's last finite state
// (by name; "" for the unnamed one), and the Python exception that caused it, if any.
class PlantFault : public RuntimeFault {
 public:
  PlantFault(const std::string& what, const Plant& plant, pybind11::object cause = {});
  double t;
  std::vector<std::pair<std::string, PlantState>> states;
  pybind11::object cause;
};

// The plant state as a dict of floats, SI: t, y, v, z, x_v, w_v, p_a, p_b, f_friction,
// f_hydraulic.
pybind11::dict StateDict(const PlantState& s);

// Calls body; a RuntimeFault it throws comes out as a PlantFault of `plant`.
template <class Body>
auto WithPlantFaults(const Plant& plant, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const PlantFault&) {
    throw;
  } catch (const RuntimeFault& fault) {
    throw PlantFault(fault.what(), plant);
  }
}

// Registers the translation of InputError, RuntimeFault and PlantFault to the exceptions of
// nhms/_errors.py.
void RegisterErrors();

}  // namespace nhms::python
