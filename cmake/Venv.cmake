# The virtual environment scripts/setup makes in <source>/.venv for what Debian lacks (PyPI's lcm,
# fmpy, cma, ...): its python3, found by path, never the python on PATH, and a test of which
# modules it imports, for the parts built on them (PythonLcm.cmake, Fmi.cmake, apps/ nhms-tune).
find_program(NHMS_VENV_PYTHON python3 PATHS ${PROJECT_SOURCE_DIR}/.venv/bin NO_DEFAULT_PATH
             DOC "python3 of the virtual environment scripts/setup makes")

# nhms_venv_python_with(OUT module...): OUT is NHMS_VENV_PYTHON when it imports every module,
# else empty.
function(nhms_venv_python_with out)
  set(${out} "" PARENT_SCOPE)
  if(NOT NHMS_VENV_PYTHON)
    return()
  endif()
  list(JOIN ARGN ", " modules)
  execute_process(COMMAND ${NHMS_VENV_PYTHON} -W ignore -c "import ${modules}"
                  RESULT_VARIABLE imported OUTPUT_QUIET ERROR_QUIET)
  if(imported EQUAL 0)
    set(${out} ${NHMS_VENV_PYTHON} PARENT_SCOPE)
  endif()
endfunction()
