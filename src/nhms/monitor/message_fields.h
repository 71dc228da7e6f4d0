#pragma once
// The fields of an encoded nhms message as name/value text, for monitors to show: the type is
// told by the fingerprint (messages.h), the bytes must decode exactly (no short or trailing bytes).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nhms {

struct MessageField {
  std::string name;   // as in lcm_types/*.lcm; array elements as "theta_hat[0]"
  std::string value;  // integers exactly, doubles with 6 significant digits, strings quoted
};

// Nothing when the bytes carry none of the nhms types or do not decode as the one they name.
std::optional<std::vector<MessageField>> DecodeMessageFields(const std::uint8_t* data, int size);

}  // namespace nhms
