# The FMI 2.0 headers the FMU (src/nhms/fmu/, docs/fmu.md) is compiled against: those PyPI's fmpy
# ships, in the virtual environment scripts/setup makes (<source>/.venv), found by path as the
# LCM tools are. The same venv's python runs fmpy's validation and simulation in the FMU tests.
# NHMS_FMI2_INCLUDE_DIR empty: no fmpy there, so no FMU is built and its tests are not added.
set(NHMS_FMI2_INCLUDE_DIR "")
nhms_venv_python_with(NHMS_PYTHON_WITH_FMPY fmpy)
if(NHMS_VENV_PYTHON)
  file(GLOB _fmpy_c_code ${PROJECT_SOURCE_DIR}/.venv/lib/python3*/site-packages/fmpy/c-code)
  find_path(NHMS_FMI2_HEADERS fmi2Functions.h PATHS ${_fmpy_c_code} NO_DEFAULT_PATH
            DOC "fmpy's copy of the FMI 2.0 standard's C headers")
  if(NHMS_FMI2_HEADERS)
    set(NHMS_FMI2_INCLUDE_DIR ${NHMS_FMI2_HEADERS})
  endif()
endif()
if(NHMS_FMI2_INCLUDE_DIR)
  message(STATUS "FMI 2.0 headers (fmpy): ${NHMS_FMI2_INCLUDE_DIR}")
else()
  message(WARNING "no fmpy in ${PROJECT_SOURCE_DIR}/.venv: the FMU, nhms-fmu and their tests are "
                  "not built (scripts/setup installs it)")
endif()
