# The Python package `nhms` (python/): pybind11 bindings over the libraries, on by default where
# Debian's pybind11-dev and python3-dev are installed. The interpreter is found here, once: the
# module is built for it, and the tests run pytest with it (under `pip install .`,
# scikit-build-core names the virtual environment's own).
set(PYBIND11_FINDPYTHON ON)
# Debian's python3, whose numpy, pytest and dask scripts/setup installs, not whichever python is
# first on PATH (a pyenv shim, say); scikit-build-core sets Python_EXECUTABLE to the venv's.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
# Not by default in the sanitizer and fuzz builds: a module with ASan's runtime does not load into
# an interpreter without it, and pytest runs on the release build's.
set(_nhms_python_default OFF)
if(pybind11_FOUND AND NOT NHMS_SANITIZE AND NOT NHMS_BUILD_FUZZERS)
  set(_nhms_python_default ON)
endif()
option(NHMS_BUILD_PYTHON "Build the Python package nhms (pybind11)" ${_nhms_python_default})
if(NHMS_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "NHMS_BUILD_PYTHON needs pybind11 and Python's headers (pybind11-dev, "
                      "python3-dev; scripts/setup installs them)")
endif()
if(NHMS_BUILD_PYTHON)
  message(STATUS "Python package nhms for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
elseif(NOT pybind11_FOUND)
  message(STATUS "no pybind11: the Python package nhms is not built (scripts/setup installs it)")
endif()
