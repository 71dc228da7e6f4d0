#pragma once
// The setpoint message's fields, each named once, for the prints of them
// (lcm_types/setpoint_t.lcm; tests/transport/message_field_lists_test.cc keeps the two the
// same). Adding a field: its line in the .lcm and its line here.

namespace nhms {

// Calls visit(name, member...) for each field of setpoint_t but its mac, in the .lcm's order.
template <class Visit, class... Messages>
void ForEachSetpointMessageField(Visit&& visit, Messages&... messages) {
  visit("utime", messages.utime...);
  visit("position", messages.position...);
}

}  // namespace nhms
