#pragma once
// The command message's fields, each named once: the conversions, checks and prints of them take
// this list (lcm_types/command_t.lcm; tests/transport/message_field_lists_test.cc keeps the two
// the same). Adding a field: its line in the .lcm and its line here; a control output also its
// member in ControlOutput (signals.h), which shares the names.

namespace nhms {

// Calls visit(name, member...) for each output that ControlOutput and command_t hold by the
// same name (doubles), with that member of each of `objects`.
template <class Visit, class... Objects>
void ForEachControlOutput(Visit&& visit, Objects&... objects) {
  visit("u", objects.u...);
  visit("p_l_desired", objects.p_l_desired...);
}

// Calls visit(name, member...) for each field of command_t but its mac, in the .lcm's order.
template <class Visit, class... Messages>
void ForEachCommandMessageField(Visit&& visit, Messages&... messages) {
  visit("utime", messages.utime...);
  visit("seq", messages.seq...);
  ForEachControlOutput(visit, messages...);
  visit("controller", messages.controller...);
  visit("controller_session", messages.controller_session...);
  visit("sim_session", messages.sim_session...);
}

}  // namespace nhms
