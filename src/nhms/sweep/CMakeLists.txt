# nhms_sweep: many closed-loop runs at once (nhms-sweep): the spec, its plant cases and runs, the
# engines that run them (threads here, or Dask's distributed scheduler) and the outputs.
add_library(nhms_sweep
  dask_engine.cc
  local_engine.cc
  python_program.cc
  sweep_cases.cc
  sweep_outputs.cc
  sweep_plan.cc
  sweep_row.cc
  sweep_run.cc
  sweep_spec.cc
)
target_link_libraries(nhms_sweep PUBLIC nhms_experiment nhms_figures yaml-cpp PRIVATE Threads::Threads)

# Debian's interpreter, where python3-distributed and python3-matplotlib are (see python_program.h).
find_program(NHMS_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
target_compile_definitions(nhms_sweep PRIVATE NHMS_PYTHON3="${NHMS_PYTHON3}")
