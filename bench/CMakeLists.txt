# Google Benchmark programs

# ns per plant step with the plugins, beside bare mj_step on the same MJCF without them.
add_executable(nhms-bench-plant plant_step_bench.cc)
target_link_libraries(nhms-bench-plant PRIVATE nhms_plant benchmark::benchmark)
target_compile_definitions(nhms-bench-plant PRIVATE NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# ns per message: encode, encode and sign (HMAC-SHA-256), decode, decode and check, for three types.
add_executable(nhms-bench-message message_bench.cc)
target_link_libraries(nhms-bench-message PRIVATE nhms_transport benchmark::benchmark)

# A timing program (not Google Benchmark: it times processes): lockstep over LCM beside the
# in-process loop, and realtime period jitter and command latency. Runs nhms-sim/nhms-ctrl beside it.
add_executable(nhms-bench-lcm lcm_bench.cc)
target_link_libraries(nhms-bench-lcm PRIVATE nhms_experiment nhms_nodes CLI11::CLI11)
add_dependencies(nhms-bench-lcm nhms-sim nhms-ctrl)

# The bare LCM round trip: a signed sensor message to an echo peer (this program again) and back,
# nothing else; the floor of a lockstep period's transport (scripts/performance).
add_executable(nhms-bench-echo lcm_echo_bench.cc)
target_link_libraries(nhms-bench-echo PRIVATE nhms_transport nhms_process CLI11::CLI11)

# Wake-up lateness of a bare SCHED_FIFO sleeper and the hypervisor's steal time: what the machine
# gives the rig (scripts/realtime-bench runs it beside each case).
add_executable(nhms-bench-wakeup wakeup_bench.cc)
target_link_libraries(nhms-bench-wakeup PRIVATE nhms_nodes CLI11::CLI11)

# One control update of each controller, one Bessel step (inputs recorded from the paper run).
add_executable(nhms-bench-control control_bench.cc)
target_link_libraries(nhms-bench-control PRIVATE nhms_experiment benchmark::benchmark)
target_compile_definitions(nhms-bench-control PRIVATE NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The whole paper scenario in process and as two processes over LCM in lockstep.
add_executable(nhms-bench-scenario scenario_bench.cc)
target_link_libraries(nhms-bench-scenario PRIVATE nhms_experiment benchmark::benchmark)
target_compile_definitions(nhms-bench-scenario PRIVATE NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  NHMS_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(nhms-bench-scenario nhms-sim nhms-ctrl)

# Runs per second of nhms-sweep's local engine, one thread against every core.
add_executable(nhms-bench-sweep sweep_bench.cc)
target_link_libraries(nhms-bench-sweep PRIVATE nhms_sweep benchmark::benchmark)
target_compile_definitions(nhms-bench-sweep PRIVATE NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# One control period through the FMU's FMI functions beside Plant::AdvanceVoltage (docs/fmu.md).
if(TARGET nhms_fmu)
  add_executable(nhms-bench-fmu fmu_bench.cc)
  target_link_libraries(nhms-bench-fmu PRIVATE nhms_fmu benchmark::benchmark)
  target_compile_definitions(nhms-bench-fmu PRIVATE NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# One fit of nhms-identify (docs/identification.md): its time against the record's length and the
# number of parameters, on a synthetic rig's closed-loop excitation record.
add_executable(nhms-bench-identification identification_bench.cc)
target_link_libraries(nhms-bench-identification PRIVATE nhms_identification nhms_excitation
  benchmark::benchmark)
target_compile_definitions(nhms-bench-identification PRIVATE NHMS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
