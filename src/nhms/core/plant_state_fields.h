#pragma once
// The plant state message's fields, each named once: the conversions, the open-loop CSV and the
// prints of them take this list (lcm_types/plant_state_t.lcm;
// tests/transport/message_field_lists_test.cc keeps the two the same). Adding a field: its line
// in the .lcm and its line here; a state or force also its member in PlantState (signals.h),
// which shares the names.

namespace nhms {

// Calls visit(name, member...) for each state and force at t that PlantState and plant_state_t
// hold by the same name (doubles), with that member of each of `objects`.
template <class Visit, class... Objects>
void ForEachPlantStateQuantity(Visit&& visit, Objects&... objects) {
  visit("y", objects.y...);
  visit("v", objects.v...);
  visit("z", objects.z...);
  visit("x_v", objects.x_v...);
  visit("w_v", objects.w_v...);
  visit("p_a", objects.p_a...);
  visit("p_b", objects.p_b...);
  visit("f_friction", objects.f_friction...);
  visit("f_hydraulic", objects.f_hydraulic...);
}

// Calls visit(name, member...) for each field of plant_state_t but its mac, in the .lcm's order.
template <class Visit, class... Messages>
void ForEachPlantStateMessageField(Visit&& visit, Messages&... messages) {
  visit("utime", messages.utime...);
  visit("seq", messages.seq...);
  visit("t", messages.t...);
  ForEachPlantStateQuantity(visit, messages...);
}

}  // namespace nhms
