#pragma once
// What a fuzz target asserts: a broken invariant aborts, so libFuzzer keeps the input as a crash.

#include <cstdio>
#include <cstdlib>
#include <string>

#define NHMS_FUZZ_CHECK(condition, detail)                                                       \
  do {                                                                                           \
    if (!(condition)) {                                                                          \
      std::fprintf(stderr, "%s:%d: fuzz check failed: %s: %s\n", __FILE__, __LINE__, #condition, \
                   std::string(detail).c_str());                                                 \
      std::abort();                                                                              \
    }                                                                                            \
  } while (false)

namespace nhms::fuzz {

// The rule for every InputError: one line that starts with the source it names.
inline void CheckOneLineNaming(const std::string& message, const std::string& source) {
  NHMS_FUZZ_CHECK(message.find('\n') == std::string::npos, message);
  NHMS_FUZZ_CHECK(message.rfind(source, 0) == 0, message);
}

}  // namespace nhms::fuzz
