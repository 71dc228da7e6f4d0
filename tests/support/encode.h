#pragma once

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace nhms::test {

// The bytes an LCM message encodes to; fails the test unless encode() wrote all of them.
template <class Msg>
std::vector<std::uint8_t> Encode(const Msg& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  EXPECT_EQ(message.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace nhms::test
