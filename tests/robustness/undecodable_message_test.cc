// Bytes on a project channel that do not decode, as crafted as a fuzzer makes them: a string
// whose length field is INT32_MIN made lcm-gen 1.3.1's decode copy `length - 1` bytes, a signed
// overflow that read ~2 GB past a 55-byte packet and crashed the receiver (found by
// fuzz/lcm_messages_fuzz.cc; cmake/LcmGenStringCheck.cmake patches the generated decode). Every
// type with a string, every length that cannot be one: counted as undecodable by the typed
// subscription, no fields for the monitors, and the latest good message kept.
//
// Truncated bytes, trailing bytes and another type's fingerprint:
// tests/transport/subscription_test.cc
// MemqTest.CountsBytesThatDoNotDecodeAndKeepsTheLatestGoodMessage.

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/monitor/message_fields.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

#include "support/encode.h"

namespace nhms {
namespace {

constexpr char kProbe[] = "robustness-probe";

using test::Encode;

// `bytes` with the int32 length field of the string kProbe set to `length` (big-endian).
std::vector<std::uint8_t> WithStringLength(std::vector<std::uint8_t> bytes, std::int32_t length) {
  const std::string text(bytes.begin(), bytes.end());
  const std::size_t at = text.find(kProbe);
  EXPECT_NE(at, std::string::npos);
  EXPECT_GE(at, 4u);
  const auto u = static_cast<std::uint32_t>(length);
  const std::uint8_t field[4] = {static_cast<std::uint8_t>(u >> 24),
                                 static_cast<std::uint8_t>(u >> 16),
                                 static_cast<std::uint8_t>(u >> 8), static_cast<std::uint8_t>(u)};
  std::memcpy(bytes.data() + at - 4, field, 4);
  return bytes;
}

template <class Msg>
void ExpectImpossibleStringLengthsRefused(Msg message, std::string Msg::*string_field) {
  message.*string_field = kProbe;
  LcmTransport transport("memq://");
  transport.SetDropFilter({});
  Subscription<Msg> subscription(transport, "NHMS_ROBUSTNESS");
  const std::vector<std::uint8_t> good = Encode(message);
  transport.PublishBytes("NHMS_ROBUSTNESS", good.data(), static_cast<int>(good.size()));
  transport.Drain();
  ASSERT_EQ(subscription.received_count(), 1);

  const std::int32_t lengths[] = {std::numeric_limits<std::int32_t>::min(),
                                  std::numeric_limits<std::int32_t>::min() + 1, -5, -1, 0};
  for (const std::int32_t length : lengths) {
    SCOPED_TRACE("string length " + std::to_string(length));
    const std::vector<std::uint8_t> bad = WithStringLength(good, length);
    EXPECT_FALSE(DecodeMessageFields(bad.data(), static_cast<int>(bad.size())).has_value());
    transport.PublishBytes("NHMS_ROBUSTNESS", bad.data(), static_cast<int>(bad.size()));
    transport.Drain();
  }
  EXPECT_EQ(subscription.undecodable_count(), static_cast<std::int64_t>(std::size(lengths)));
  EXPECT_EQ(subscription.received_count(), 1);
  EXPECT_EQ(subscription.latest().*string_field, kProbe);
}

TEST(UndecodableMessage, ImpossibleStringLengthInACommand) {
  ExpectImpossibleStringLengthsRefused(command_t{}, &command_t::controller);
}

TEST(UndecodableMessage, ImpossibleStringLengthInAControllerState) {
  ExpectImpossibleStringLengthsRefused(controller_state_t{}, &controller_state_t::controller);
}

TEST(UndecodableMessage, ImpossibleStringLengthInASimStatus) {
  ExpectImpossibleStringLengthsRefused(sim_status_t{}, &sim_status_t::mode);
}

}  // namespace
}  // namespace nhms
