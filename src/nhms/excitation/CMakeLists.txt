# nhms_excitation: input signals designed for identification (multisine, PRBS, chirp, steps) and
# the closed-loop experiment that adds one to a stabilising controller's voltage.
add_library(nhms_excitation
  chirp.cc
  excitation_signal.cc
  excited_controller.cc
  multisine.cc
  prbs.cc
  random_steps.cc
)
target_link_libraries(nhms_excitation PUBLIC nhms_core nhms_control nhms_experiment nhms_nodes)
