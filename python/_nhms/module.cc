// The module _nhms: the library's plant, controllers, runs and sweeps for the package nhms.

#include <pybind11/pybind11.h>

#include "nhms/core/project_files.h"

#include "bindings.h"
#include "errors.h"

namespace py = pybind11;

PYBIND11_MODULE(_nhms, m) {
  m.doc() = "nhms's C++ library for the package nhms (private: use the package's names)";
  nhms::python::RegisterErrors();
  m.def("use_project_files_from", &nhms::UseProjectFilesFrom, py::arg("directory"),
        "Where the library finds models/ and config/ when the working directory has none.");
  m.def("project_file", &nhms::ProjectFile, py::arg("relative"),
        "The path a program of nhms would open for `relative`, e.g. 'models/nhms.xml'.");
  nhms::python::BindPlant(m);
  nhms::python::BindControllers(m);
  nhms::python::BindRuns(m);
  nhms::python::BindSweeps(m);
}
