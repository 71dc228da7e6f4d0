#pragma once
// The reference message's fields, each named once, for the prints of them
// (lcm_types/reference_t.lcm; tests/transport/message_field_lists_test.cc keeps the two the
// same). Adding a field: its line in the .lcm and its line here. Reference (signals.h) names the
// derivatives otherwise (y, dy, ddy, higher[]): transport/messages.cc maps them.

namespace nhms {

// Calls visit(name, member...) for each field of reference_t but its mac, in the .lcm's order.
template <class Visit, class... Messages>
void ForEachReferenceMessageField(Visit&& visit, Messages&... messages) {
  visit("utime", messages.utime...);
  visit("seq", messages.seq...);
  visit("t", messages.t...);
  visit("scenario", messages.scenario...);
  visit("y_r", messages.y_r...);
  visit("dy_r", messages.dy_r...);
  visit("ddy_r", messages.ddy_r...);
  visit("d3y_r", messages.d3y_r...);
  visit("d4y_r", messages.d4y_r...);
  visit("d5y_r", messages.d5y_r...);
  visit("sim_session", messages.sim_session...);
}

}  // namespace nhms
