#pragma once
// The controller state's telemetry fields, each named once: the estimates and errors a
// controller exposes, in the order the NHMS_CONTROLLER_STATE message, the trace CSV and the
// fault description show them. ControllerState (signals.h) and the LCM type controller_state_t
// hold them by the same names, so one list serves every copy, check and print of them.
//
// Adding such a field: its member in ControllerState, its line in lcm_types/
// controller_state_t.lcm, and its line here. The reference (y_r, dy_r, ddy_r: ControllerState's
// `reference`), p_l_desired, u and setpoints_refused have places of their own in each format.
// The message's other fields (stamps, sessions, counts) are listed once below, with the
// estimates in their place (tests/transport/message_field_lists_test.cc checks it against the
// .lcm): adding one is its line in the .lcm and its line there.

namespace nhms {

// Calls visit(name, unit, member...) for each field, with that member of each of `objects`:
// a double, or std::array / C array of doubles for theta_hat.
template <class Visit, class... Objects>
void ForEachControllerEstimate(Visit&& visit, Objects&... objects) {
  visit("z1", "m", objects.z1...);
  visit("z2", "m/s", objects.z2...);
  visit("theta_hat", "1/s^2, 1/s", objects.theta_hat...);
  visit("rho_hat", "kg/m^2", objects.rho_hat...);
  visit("beta0_hat", "1/s^2", objects.beta0_hat...);
  visit("beta1_hat", "1/s", objects.beta1_hat...);
  visit("zf0_hat", "m", objects.zf0_hat...);
  visit("zf1_hat", "m", objects.zf1_hat...);
}

// Calls visit(name, member...) for each field of controller_state_t but its mac, in the .lcm's
// order, the estimates by the list above. insecure is an LCM boolean (int8_t).
template <class Visit, class... Messages>
void ForEachControllerStateMessageField(Visit&& visit, Messages&... messages) {
  visit("utime", messages.utime...);
  visit("seq", messages.seq...);
  visit("t", messages.t...);
  visit("controller", messages.controller...);
  visit("y_r", messages.y_r...);
  visit("dy_r", messages.dy_r...);
  visit("ddy_r", messages.ddy_r...);
  ForEachControllerEstimate(
      [&visit](const char* name, const char* /*unit*/, auto&... values) { visit(name, values...); },
      messages...);
  visit("p_l_desired", messages.p_l_desired...);
  visit("u", messages.u...);
  visit("setpoints_refused", messages.setpoints_refused...);
  visit("controller_session", messages.controller_session...);
  visit("sim_session", messages.sim_session...);
  visit("sensors_other_sim", messages.sensors_other_sim...);
  visit("insecure", messages.insecure...);
  visit("sensors_unauthenticated", messages.sensors_unauthenticated...);
  visit("sim_status_unauthenticated", messages.sim_status_unauthenticated...);
  visit("setpoints_unauthenticated", messages.setpoints_unauthenticated...);
  visit("unauthenticated_sender", messages.unauthenticated_sender...);
}

}  // namespace nhms
