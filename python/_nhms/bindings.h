#pragma once
// The parts of the module _nhms, each bound by its own file: the private layer under the Python
// package nhms (python/nhms/), which gives them their public names, docstrings and types.

#include <pybind11/pybind11.h>

namespace nhms::python {

void BindPlant(pybind11::module_& m);        // plant_bindings.cc
void BindControllers(pybind11::module_& m);  // controller_bindings.cc
void BindRuns(pybind11::module_& m);         // run_bindings.cc
void BindSweeps(pybind11::module_& m);       // sweep_bindings.cc

}  // namespace nhms::python
