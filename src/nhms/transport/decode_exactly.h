#pragma once
// The one test of "these bytes are a Msg" that every receiver of nhms messages applies.

#include <cstdint>

namespace nhms {

// Decodes `message` from exactly `size` bytes: false on another type's fingerprint, short
// bytes, trailing bytes, or an impossible string length. (lcm-gen 1.3.1's own decode overruns
// the buffer on a negative string length and throws on a zero one; the build patches the
// generated headers to refuse both, cmake/LcmGenStringCheck.cmake.)
template <class Msg>
bool DecodeExactly(Msg& message, const std::uint8_t* data, int size) {
  return message.decode(data, 0, size) == size;
}

}  // namespace nhms
