#pragma once
// The setpoint answer message's fields, each named once, for the prints of them
// (lcm_types/setpoint_answer_t.lcm; tests/transport/message_field_lists_test.cc keeps the two
// the same). Adding a field: its line in the .lcm and its line here.

namespace nhms {

// Calls visit(name, member...) for each field of setpoint_answer_t but its mac, in the .lcm's
// order. taken is an LCM boolean (int8_t).
template <class Visit, class... Messages>
void ForEachSetpointAnswerMessageField(Visit&& visit, Messages&... messages) {
  visit("utime", messages.utime...);
  visit("position", messages.position...);
  visit("taken", messages.taken...);
  visit("refusal", messages.refusal...);
  visit("limit", messages.limit...);
  visit("answered_by", messages.answered_by...);
}

}  // namespace nhms
