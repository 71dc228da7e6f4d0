# Tests of nhms-sweep: the spec and its cases (library), the program on bad specs and with any
# --jobs, and the Dask engine against the local one (python3-distributed, from scripts/setup).
nhms_add_test(sweep_test ALL_CORES
  SOURCES
    dask_engine_test.cc
    robustness_cases_test.cc
    sweep_cases_test.cc
    sweep_outputs_test.cc
    sweep_program_test.cc
  LIBS nhms_sweep nhms_test_support)
add_dependencies(sweep_test nhms-sweep)
