#pragma once
// The sensor message's fields, each named once: the conversions, checks and prints of them take
// this list (lcm_types/sensor_t.lcm; tests/transport/message_field_lists_test.cc keeps the two
// the same). Adding a field: its line in the .lcm and its line here; a measured quantity also
// its member in SensorSample (signals.h), which shares the names.

namespace nhms {

// Calls visit(name, member...) for each quantity measured at t that SensorSample and sensor_t
// hold by the same name (doubles), with that member of each of `objects`.
template <class Visit, class... Objects>
void ForEachSensorQuantity(Visit&& visit, Objects&... objects) {
  visit("y", objects.y...);
  visit("v", objects.v...);
  visit("p_a", objects.p_a...);
  visit("p_b", objects.p_b...);
}

// Calls visit(name, member...) for each field of sensor_t but its mac, in the .lcm's order.
template <class Visit, class... Messages>
void ForEachSensorMessageField(Visit&& visit, Messages&... messages) {
  visit("utime", messages.utime...);
  visit("seq", messages.seq...);
  visit("t", messages.t...);
  ForEachSensorQuantity(visit, messages...);
  visit("sim_session", messages.sim_session...);
  visit("controller_session", messages.controller_session...);
}

}  // namespace nhms
