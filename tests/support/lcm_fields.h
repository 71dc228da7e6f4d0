#pragma once
// The nhms LCM types as their lcm_types/*.lcm files declare them, for tests that check a field
// list or a print of the messages against the .lcm itself.

#include <string>
#include <vector>

namespace nhms::test {

struct LcmField {
  std::string name;
  int length = 0;  // array length; 0: not an array
};

// The fields of struct `type` in lcm_types/<type>.lcm, in order, without the mac (the
// encoding's signature, not a value). A gtest failure when the file cannot be read or parsed.
std::vector<LcmField> LcmFields(const std::string& type);

// The types lcm_types/ declares, one per .lcm file (e.g. "sim_status_t"), sorted.
std::vector<std::string> LcmTypes();

}  // namespace nhms::test
