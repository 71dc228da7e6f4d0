#include "nhms/nodes/control_responder.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/sensor_fields.h"
#include "nhms/nodes/setpoint_answer.h"
#include "nhms/transport/session_id.h"

namespace nhms {
namespace {

bool IsFinite(const sensor_t& s) {
  bool finite = std::isfinite(s.t);
  ForEachSensorQuantity(
      [&](const char* /*name*/, double x) { finite = finite && std::isfinite(x); }, s);
  return finite;
}

}  // namespace

ControlResponder::ControlResponder(Transport& transport, const ChannelNames& channels,
                                   ControlNode& node, std::string controller,
                                   const ControlResponderOptions& options)
    : transport_(transport),
      channels_(channels),
      node_(node),
      controller_(std::move(controller)),
      options_(options),
      session_(NewSessionId()),
      sensors_(transport, channels.sensor, [this](const sensor_t& m) { OnSensor(m); }),
      setpoints_(transport, channels.setpoint, [this](const setpoint_t& m) { OnSetpoint(m); }),
      sim_status_(transport, channels.sim_status,
                  [this](const sim_status_t& m) { OnSimStatus(m); }) {
  const auto refused = [this](const std::string& channel, const auto& message) {
    unauthenticated_.Refused(channel, message);
  };
  sensors_.OnUnauthenticated(refused);
  setpoints_.OnUnauthenticated(refused);
  sim_status_.OnUnauthenticated(refused);
  if (options_.ideal_inner_loop) node_.controller().BypassInnerLoop();
  if (options_.follow_setpoints) {
    if (node_.setpoint_scenario() == nullptr) {
      throw InputError("controller node: following setpoints needs the setpoint scenario (has '" +
                       node_.scenario().name() + "')");
    }
  }
}

void ControlResponder::OnSensor(const sensor_t& sensor) {
  if (!IsFinite(sensor)) {
    ++stats_.sensors_refused;
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  const bool other_sim = answered_seq_ && sensor.sim_session != served_sim_;
  if (other_sim && now - served_sim_heard_ <= options_.takeover_after) {
    ++stats_.sensors_other_sim;
    return;
  }
  if (other_sim) paired_ = false;  // the served sim is gone: serve this one
  CheckPartner(sensor);
  served_sim_ = sensor.sim_session;
  served_sim_heard_ = now;
  if (!other_sim && answered_seq_ && sensor.seq == *answered_seq_) {
    ++stats_.repeats_answered;
    Publish();
    return;
  }
  // A sim draws its session once per run: seq 0 again within the served session is a replay,
  // never a new run (it would reset the controller mid-run).
  const bool new_run = !answered_seq_ || other_sim;
  if (!new_run && sensor.seq < *answered_seq_) {
    ++stats_.sensors_old;
    return;
  }
  if (options_.duration_s > 0 && sensor.t >= options_.duration_s - 0.5 * node_.period()) {
    // Past the duration: the sim has taken the last answer.
    if (stats_.answered > 0) finished_ = true;
    return;
  }
  if (new_run) {
    if (answered_seq_) node_.Reset();
    ++stats_.runs;
    if (other_sim) sim_checked_ = false;
  }
  const ControlOutput output = node_.Step(ToSensorSample(sensor));
  answered_seq_ = sensor.seq;
  command_ = ToCommandMessage(output, sensor, controller_, session_);
  state_ = ToControllerStateMessage(node_.state(), sensor.seq, controller_);
  state_.controller_session = session_;
  state_.sim_session = served_sim_;
  state_.sensors_other_sim = stats_.sensors_other_sim;
  state_.insecure = !transport_.authenticated();
  state_.sensors_unauthenticated = sensors_.unauthenticated_count();
  state_.sim_status_unauthenticated = sim_status_.unauthenticated_count();
  state_.setpoints_unauthenticated = setpoints_.unauthenticated_count();
  state_.unauthenticated_sender = unauthenticated_.newest();
  reference_ = ToReferenceMessage(node_.reference(), sensor.t, sensor.seq, served_sim_,
                                  node_.scenario().name());
  ++stats_.answered;
  Publish();
}

std::int64_t ControlResponder::unauthenticated() const {
  return sensors_.unauthenticated_count() + sim_status_.unauthenticated_count() +
         setpoints_.unauthenticated_count();
}

void ControlResponder::OnSimStatus(const sim_status_t& status) {
  if (!answered_seq_ || status.sim_session != served_sim_) return;  // not the sim served
  if (!sim_checked_) {
    CheckSim(status);
    sim_checked_ = true;
  }
  if (status.finished && stats_.answered > 0) finished_ = true;
}

void ControlResponder::CheckSim(const sim_status_t& status) const {
  const std::string sim = "the sim on " + channels_.sim_status;
  if (std::fabs(status.control_period - node_.period()) > 1e-9 * node_.period()) {
    throw InputError(sim + " runs a control period of " + FormatNumber(status.control_period) +
                     " s but the controller's is " + FormatNumber(node_.period()) +
                     " s (control_period): run nhms-sim with --period " +
                     FormatNumber(node_.period()));
  }
  if (status.ideal_inner_loop != options_.ideal_inner_loop) {
    throw InputError(sim + (status.ideal_inner_loop ? " bypasses" : " drives") +
                     " the valve but the controller was started " +
                     (options_.ideal_inner_loop ? "with" : "without") +
                     " --ideal-inner-loop: start both with it or both without");
  }
  if (options_.config == nullptr) return;
  CheckValveRange(*options_.config, status.u_max, sim);
  if (options_.follow_setpoints) CheckSetpointStroke(*options_.config, status.stroke, sim);
}

void ControlResponder::CheckPartner(const sensor_t& sensor) {
  if (sensor.controller_session == session_) paired_ = true;
  if (sensor.controller_session == 0 || sensor.controller_session == session_) return;
  const std::string who = channels_.sensor + ": the sim there (" +
                          DescribeSession(sensor.sim_session) + ") obeys another controller (" +
                          DescribeSession(sensor.controller_session) + ")";
  if (paired_) {
    throw RuntimeFault(who + ": it let this one go after a silence past its watchdog");
  }
  throw InputError(who +
                   ": refusing to be a second controller on these channels "
                   "(--channel-prefix)");
}

void ControlResponder::Publish() {
  transport_.Publish(channels_.command, command_);  // first: the sim waits for it
  transport_.Publish(channels_.controller_state, state_);
  transport_.Publish(channels_.reference, reference_);
}

void ControlResponder::OnSetpoint(const setpoint_t& setpoint) {
  if (!options_.follow_setpoints) return;
  // The scenario refuses (and counts, for the controller state) what the stroke cannot take.
  const setpoint_answer_t answer =
      OfferSetpoint(*node_.setpoint_scenario(), setpoint, "nhms-ctrl " + controller_);
  if (answer.taken) {
    ++stats_.setpoints_taken;
  } else if (answer.refusal == "not finite") {
    ++stats_.setpoints_non_finite;
  } else {
    ++stats_.setpoints_beyond_stroke;
  }
  transport_.Publish(channels_.setpoint_answer, answer);
}

}  // namespace nhms
