# The Python that runs controllers written in Python (examples/python/): the virtual environment
# scripts/setup makes in <source>/.venv with PyPI's `lcm` package (Debian has no python3-lcm).
# Never the python on PATH. NHMS_PYTHON_WITH_LCM is that interpreter, or empty where the
# environment is missing or cannot import lcm; the tests that need it then say so and skip.
find_program(NHMS_VENV_PYTHON python3 PATHS ${PROJECT_SOURCE_DIR}/.venv/bin NO_DEFAULT_PATH
             DOC "python3 of the virtual environment with the lcm package (scripts/setup)")
set(NHMS_PYTHON_WITH_LCM "")
if(NHMS_VENV_PYTHON)
  execute_process(COMMAND ${NHMS_VENV_PYTHON} -c "import lcm"
                  RESULT_VARIABLE _lcm_import ERROR_QUIET OUTPUT_QUIET)
  if(_lcm_import EQUAL 0)
    set(NHMS_PYTHON_WITH_LCM ${NHMS_VENV_PYTHON})
  endif()
endif()
if(NHMS_PYTHON_WITH_LCM)
  message(STATUS "Python with lcm: ${NHMS_PYTHON_WITH_LCM}")
else()
  message(WARNING "no ${PROJECT_SOURCE_DIR}/.venv whose python3 imports lcm: the Python controller "
                  "test will skip (scripts/setup makes it)")
endif()
