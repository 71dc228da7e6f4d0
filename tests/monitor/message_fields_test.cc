// The decoded fields nhms-spy shows, and the spy's table around them.
#include "nhms/monitor/message_fields.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/monitor/spy_table.h"
#include "nhms/transport/messages.h"

#include "support/encode.h"
#include "support/lcm_fields.h"

namespace nhms {
namespace {

using test::Encode;

std::map<std::string, std::string> AsMap(const std::vector<MessageField>& fields) {
  std::map<std::string, std::string> out;
  for (const MessageField& f : fields) out[f.name] = f.value;
  return out;
}

TEST(MessageFieldsTest, EveryFieldOfASensorMessageInOrder) {
  SensorSample sample;
  sample.t = 1.25;
  sample.y = 0.0123456789;
  sample.v = -0.5;
  sample.p_a = 5.5e6;
  sample.p_b = 4.5e6;
  const auto bytes = Encode(ToSensorMessage(sample, 250));
  const auto fields = DecodeMessageFields(bytes.data(), static_cast<int>(bytes.size()));
  ASSERT_TRUE(fields);
  std::vector<std::string> names;
  for (const MessageField& f : *fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"utime", "seq", "t", "y", "v", "p_a", "p_b",
                                             "sim_session", "controller_session"}));
  const auto values = AsMap(*fields);
  EXPECT_EQ(values.at("utime"), "1250000");
  EXPECT_EQ(values.at("seq"), "250");
  EXPECT_EQ(values.at("y"), "0.0123457");
  EXPECT_EQ(values.at("p_a"), "5.5e+06");
}

TEST(MessageFieldsTest, ArraysStringsAndBooleans) {
  controller_state_t state{};
  state.controller = "casc-lugre";
  state.theta_hat[1] = 42.0;
  const auto state_bytes = Encode(state);
  const auto fields = DecodeMessageFields(state_bytes.data(), static_cast<int>(state_bytes.size()));
  ASSERT_TRUE(fields);
  EXPECT_EQ(AsMap(*fields).at("controller"), "\"casc-lugre\"");
  EXPECT_EQ(AsMap(*fields).at("theta_hat[1]"), "42");

  sim_status_t status{};
  status.mode = "realtime";
  status.watchdog_active = true;
  const auto status_bytes = Encode(status);
  const auto status_fields =
      DecodeMessageFields(status_bytes.data(), static_cast<int>(status_bytes.size()));
  ASSERT_TRUE(status_fields);
  EXPECT_EQ(AsMap(*status_fields).at("watchdog_active"), "true");
  EXPECT_EQ(AsMap(*status_fields).at("finished"), "false");
}

// What nhms-spy shows of a message of each type is every field of its .lcm, in order, arrays by
// element: a field the .lcm has and the spy's list lacks fails here.
TEST(MessageFieldsTest, EveryTypeShowsEveryFieldOfItsLcmFileInOrder) {
  const std::map<std::string, std::vector<std::uint8_t>> messages = {
      {"command_t", Encode(command_t{})},
      {"controller_state_t", Encode(controller_state_t{})},
      {"plant_state_t", Encode(plant_state_t{})},
      {"reference_t", Encode(reference_t{})},
      {"sensor_t", Encode(sensor_t{})},
      {"setpoint_answer_t", Encode(setpoint_answer_t{})},
      {"setpoint_t", Encode(setpoint_t{})},
      {"sim_status_t", Encode(sim_status_t{})},
  };
  std::vector<std::string> types;
  for (const auto& [type, bytes] : messages) {
    types.push_back(type);
    std::vector<std::string> lcm;
    for (const test::LcmField& field : test::LcmFields(type)) {
      if (field.length == 0) lcm.push_back(field.name);
      for (int i = 0; i < field.length; ++i) {
        lcm.push_back(field.name + "[" + std::to_string(i) + "]");
      }
    }
    const auto fields = DecodeMessageFields(bytes.data(), static_cast<int>(bytes.size()));
    ASSERT_TRUE(fields) << type;
    std::vector<std::string> shown;
    for (const MessageField& f : *fields) shown.push_back(f.name);
    EXPECT_EQ(shown, lcm) << type << ": nhms-spy's fields and lcm_types/" << type << ".lcm differ";
  }
  EXPECT_EQ(types, test::LcmTypes());  // every type is shown
}

TEST(MessageFieldsTest, NothingForBytesThatAreNotWhatTheirFingerprintSays) {
  const auto bytes = Encode(plant_state_t{});
  EXPECT_TRUE(DecodeMessageFields(bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_FALSE(DecodeMessageFields(bytes.data(), static_cast<int>(bytes.size()) - 1));
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_FALSE(DecodeMessageFields(longer.data(), static_cast<int>(longer.size())));
  EXPECT_FALSE(DecodeMessageFields(bytes.data(), 4));
  // Corrupt string lengths: one past the end (decode fails), and 0, on which lcm-gen's decode
  // throws std::length_error; it is caught.
  const auto command = Encode(ToCommandMessage({}, sensor_t{}, "pi"));
  constexpr std::size_t kLength = 8 + 8 + 8 + 8 + 8;  // hash, utime, seq, u, p_l_desired
  for (const std::uint8_t high_byte : {std::uint8_t{0x7f}, std::uint8_t{0}}) {
    auto corrupt = command;
    corrupt[kLength] = high_byte;
    if (high_byte == 0) corrupt[kLength + 3] = 0;
    EXPECT_FALSE(DecodeMessageFields(corrupt.data(), static_cast<int>(corrupt.size())));
  }
}

TEST(SpyTableTest, OneRowPerChannelAndTheFieldsOfTheSelectedOne) {
  ChannelSnapshot sensor;
  sensor.channel = "NHMS_SENSOR";
  sensor.type = "nhms.sensor_t";
  sensor.count = 400;
  sensor.rate_hz = 200.0;
  sensor.period_ms = 5.0;
  sensor.jitter_ms = 0.123;
  sensor.latest = Encode(ToSensorMessage(SensorSample{}, 399));
  ChannelSnapshot other;
  other.channel = "SOMETHING_ELSE";
  other.type = "?";
  other.count = 3;
  other.undecodable = 3;
  other.latest = {1, 2, 3};

  SpyView view;
  view.url = "memq://";
  view.subscribed = ".*";
  view.window_s = 1;
  view.selected = "NHMS_SENSOR";
  const std::string table = RenderSpyTable(view, {sensor, other});
  EXPECT_NE(table.find("> NHMS_SENSOR    nhms.sensor_t"), std::string::npos) << table;
  EXPECT_NE(table.find("200.0"), std::string::npos) << table;
  EXPECT_NE(table.find("0.123"), std::string::npos) << table;
  EXPECT_NE(table.find("  seq                 399"), std::string::npos) << table;
  EXPECT_NE(table.find("jitter: standard deviation"), std::string::npos) << table;

  view.selected = "SOMETHING_ELSE";
  EXPECT_NE(RenderSpyTable(view, {sensor, other}).find("3 bytes that do not decode"),
            std::string::npos);
}

}  // namespace
}  // namespace nhms
