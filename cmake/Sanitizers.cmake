# Sanitizer builds (CMakePresets.json: "asan", "fuzz").
#
# NHMS_SANITIZE: every target with AddressSanitizer (LeakSanitizer included) and
#   UndefinedBehaviorSanitizer. Undefined behaviour stops the program like an ASan report does,
#   so a test cannot pass over it; run with UBSAN_OPTIONS=print_stacktrace=1 for the stack.
# NHMS_BUILD_FUZZERS: clang only. Every target is instrumented for libFuzzer's coverage
#   (fuzzer-no-link) with the same sanitizers; the fuzz targets themselves link libFuzzer's main.

set(_nhms_sanitizers address,undefined)
set(_nhms_sanitizer_flags -fno-omit-frame-pointer -fno-sanitize-recover=all)

if(NHMS_SANITIZE)
  add_compile_options(-fsanitize=${_nhms_sanitizers} ${_nhms_sanitizer_flags})
  add_link_options(-fsanitize=${_nhms_sanitizers})
endif()

if(NHMS_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NHMS_BUILD_FUZZERS needs clang (libFuzzer), e.g. "
                        "-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14; "
                        "got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(NOT NHMS_SANITIZE)
    add_compile_options(-fsanitize=${_nhms_sanitizers} ${_nhms_sanitizer_flags})
    add_link_options(-fsanitize=${_nhms_sanitizers})
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
