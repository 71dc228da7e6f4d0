# The Python that runs controllers written in Python (examples/python/): the venv's (Venv.cmake)
# with PyPI's `lcm` package (Debian has no python3-lcm). NHMS_PYTHON_WITH_LCM is that interpreter,
# or empty where the environment is missing or cannot import lcm; the tests that need it then say
# so and skip.
nhms_venv_python_with(NHMS_PYTHON_WITH_LCM lcm)
if(NHMS_PYTHON_WITH_LCM)
  message(STATUS "Python with lcm: ${NHMS_PYTHON_WITH_LCM}")
else()
  message(WARNING "no ${PROJECT_SOURCE_DIR}/.venv whose python3 imports lcm: the Python controller "
                  "test will skip (scripts/setup makes it)")
endif()
