#include "nhms/monitor/message_fields.h"

#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "nhms/core/command_fields.h"
#include "nhms/core/controller_state_fields.h"
#include "nhms/core/message_text.h"
#include "nhms/core/plant_state_fields.h"
#include "nhms/core/reference_fields.h"
#include "nhms/core/sensor_fields.h"
#include "nhms/core/setpoint_answer_fields.h"
#include "nhms/core/setpoint_fields.h"
#include "nhms/core/sim_status_fields.h"
#include "nhms/transport/decode_exactly.h"
#include "nhms/transport/messages.h"

namespace nhms {
namespace {

// The visitor of the field lists (core/*_fields.h): each field as name and text, in order.
class FieldList {
 public:
  void operator()(const char* name, std::int64_t value) {
    fields_.push_back({name, std::to_string(value)});
  }
  void operator()(const char* name, double value) {
    fields_.push_back({name, FormatNumber(value, 6)});
  }
  void operator()(const char* name, const std::string& value) {
    fields_.push_back({name, "\"" + value + "\""});
  }
  // An LCM boolean.
  void operator()(const char* name, std::int8_t value) {
    fields_.push_back({name, value != 0 ? "true" : "false"});
  }
  template <std::size_t N>
  void operator()(const char* name, const double (&values)[N]) {
    for (std::size_t i = 0; i < N; ++i) {
      (*this)((std::string(name) + "[" + std::to_string(i) + "]").c_str(), values[i]);
    }
  }
  std::vector<MessageField> Take() { return std::move(fields_); }

 private:
  std::vector<MessageField> fields_;
};

// Each type's fields by its one list.
void List(FieldList& l, const sensor_t& m) { ForEachSensorMessageField(l, m); }
void List(FieldList& l, const command_t& m) { ForEachCommandMessageField(l, m); }
void List(FieldList& l, const controller_state_t& m) { ForEachControllerStateMessageField(l, m); }
void List(FieldList& l, const plant_state_t& m) { ForEachPlantStateMessageField(l, m); }
void List(FieldList& l, const sim_status_t& m) { ForEachSimStatusMessageField(l, m); }
void List(FieldList& l, const reference_t& m) { ForEachReferenceMessageField(l, m); }
void List(FieldList& l, const setpoint_t& m) { ForEachSetpointMessageField(l, m); }
void List(FieldList& l, const setpoint_answer_t& m) { ForEachSetpointAnswerMessageField(l, m); }

// Decodes the bytes as the type their fingerprint names.
class FieldsDecoder {
 public:
  FieldsDecoder(const std::uint8_t* data, int size)
      : data_(data), size_(size), type_(IdentifyMessageType(data, size)) {}

  template <class Msg>
  void Visit(std::string_view name) {
    if (name != type_) return;
    Msg message{};
    if (!DecodeExactly(message, data_, size_)) return;
    FieldList list;
    List(list, message);
    fields_ = list.Take();
  }
  std::optional<std::vector<MessageField>> Take() { return std::move(fields_); }

 private:
  const std::uint8_t* data_;
  int size_;
  std::string_view type_;
  std::optional<std::vector<MessageField>> fields_;
};

}  // namespace

std::optional<std::vector<MessageField>> DecodeMessageFields(const std::uint8_t* data, int size) {
  FieldsDecoder decoder(data, size);
  ForEachMessageType(decoder);
  return decoder.Take();
}

}  // namespace nhms
