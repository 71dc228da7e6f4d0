#include "nhms/nodes/control_responder.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "nhms/core/errors.h"
#include "nhms/transport/session_id.h"

namespace nhms {
namespace {

bool IsFinite(const sensor_t& s) {
  return std::isfinite(s.t) && std::isfinite(s.y) && std::isfinite(s.v) && std::isfinite(s.p_a) &&
         std::isfinite(s.p_b);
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
      sim_status_(transport, channels.sim_status, [this](const sim_status_t& m) {
        if (m.finished && stats_.answered > 0 && m.sim_session == served_sim_) finished_ = true;
      }) {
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
  const bool new_run = !answered_seq_ || sensor.seq == 0 || other_sim;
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
    period_checked_ = false;
  } else if (!period_checked_) {
    CheckPeriod(sensor);
    period_checked_ = true;
  }
  const ControlOutput output = node_.Step(ToSensorSample(sensor));
  answered_seq_ = sensor.seq;
  answered_t_ = sensor.t;
  command_ = ToCommandMessage(output, sensor, controller_, session_);
  state_ = ToControllerStateMessage(node_.state(), sensor.seq, controller_);
  state_.controller_session = session_;
  state_.sim_session = served_sim_;
  state_.sensors_other_sim = stats_.sensors_other_sim;
  reference_ = ToReferenceMessage(node_.reference(), sensor.t, sensor.seq, served_sim_,
                                  node_.scenario().name());
  ++stats_.answered;
  Publish();
}

void ControlResponder::CheckPeriod(const sensor_t& sensor) const {
  const double spacing = (sensor.t - answered_t_) / static_cast<double>(sensor.seq - *answered_seq_);
  if (std::fabs(spacing - node_.period()) > 1e-6 * node_.period()) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "sensor messages on %s come every %.6g s but the controller's period is %.6g s "
                  "(control_period): run nhms-sim with --rate %.6g",
                  channels_.sensor.c_str(), spacing, node_.period(), 1 / node_.period());
    throw InputError(text);
  }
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
  throw InputError(who + ": refusing to be a second controller on these channels "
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
  if (node_.setpoint_scenario()->Offer(setpoint.position)) {
    ++stats_.setpoints_taken;
  } else {
    ++stats_.setpoints_refused;
  }
}

}  // namespace nhms
