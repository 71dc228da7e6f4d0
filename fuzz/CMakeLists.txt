# libFuzzer targets for the readers of untrusted input (NHMS_BUILD_FUZZERS, clang only; see
# cmake/Sanitizers.cmake). Each reads one input per call and aborts on a crash, a sanitizer report,
# an exception other than InputError, or a broken invariant of what it read.
#   build-fuzz/bin/nhms-fuzz-voltage-schedule NEW_DIR fuzz/corpus/voltage_schedule -max_total_time=20
# scripts/test runs each briefly from its seed corpus in fuzz/corpus/<target>/.

set(nhms_fuzzers)

# nhms_add_fuzzer(NAME SOURCE LIBS...): NAME links libFuzzer's main.
function(nhms_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(nhms_fuzzers ${nhms_fuzzers} ${name} PARENT_SCOPE)
endfunction()

nhms_add_fuzzer(nhms-fuzz-voltage-schedule voltage_schedule_fuzz.cc nhms_experiment)
nhms_add_fuzzer(nhms-fuzz-controller-config controller_config_fuzz.cc nhms_nodes)
nhms_add_fuzzer(nhms-fuzz-lcm-messages lcm_messages_fuzz.cc nhms_transport nhms_monitor)
nhms_add_fuzzer(nhms-fuzz-event-log event_log_fuzz.cc nhms_monitor)

add_custom_target(nhms-fuzzers DEPENDS ${nhms_fuzzers})
