#pragma once
// The sim status message's fields, each named once, for the prints of them
// (lcm_types/sim_status_t.lcm; tests/transport/message_field_lists_test.cc keeps the two the
// same). Adding a field: its line in the .lcm, its line here, and where the sim fills it in
// (nodes/sim_node.cc, SimNode::PublishStatus: the value's source, not a copy of the list).

namespace nhms {

// Calls visit(name, member...) for each field of sim_status_t but its mac, in the .lcm's order.
// Its booleans are LCM booleans (int8_t).
template <class Visit, class... Messages>
void ForEachSimStatusMessageField(Visit&& visit, Messages&... messages) {
  visit("utime", messages.utime...);
  visit("mode", messages.mode...);
  visit("ideal_inner_loop", messages.ideal_inner_loop...);
  visit("finished", messages.finished...);
  visit("steps", messages.steps...);
  visit("sensors_sent", messages.sensors_sent...);
  visit("sensor_repeats", messages.sensor_repeats...);
  visit("commands_received", messages.commands_received...);
  visit("commands_applied", messages.commands_applied...);
  visit("commands_late", messages.commands_late...);
  visit("commands_missing", messages.commands_missing...);
  visit("commands_stale", messages.commands_stale...);
  visit("commands_out_of_order", messages.commands_out_of_order...);
  visit("commands_foreign", messages.commands_foreign...);
  visit("commands_non_finite", messages.commands_non_finite...);
  visit("commands_out_of_range", messages.commands_out_of_range...);
  visit("commands_undecodable", messages.commands_undecodable...);
  visit("watchdog_active", messages.watchdog_active...);
  visit("watchdog_trips", messages.watchdog_trips...);
  visit("u_applied", messages.u_applied...);
  visit("p_l_applied", messages.p_l_applied...);
  visit("realtime_factor", messages.realtime_factor...);
  visit("sim_session", messages.sim_session...);
  visit("controller_session", messages.controller_session...);
  visit("commands_unpaired", messages.commands_unpaired...);
  visit("unpaired_controller", messages.unpaired_controller...);
  visit("commands_for_other_sim", messages.commands_for_other_sim...);
  visit("sensors_other_sim", messages.sensors_other_sim...);
  visit("u_max", messages.u_max...);
  visit("stroke", messages.stroke...);
  visit("control_period", messages.control_period...);
  visit("insecure", messages.insecure...);
  visit("commands_unauthenticated", messages.commands_unauthenticated...);
  visit("sensors_unauthenticated", messages.sensors_unauthenticated...);
  visit("setpoints_unauthenticated", messages.setpoints_unauthenticated...);
  visit("unauthenticated_sender", messages.unauthenticated_sender...);
}

}  // namespace nhms
