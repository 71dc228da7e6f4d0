#include "nhms/nodes/sim_node.h"

#include <cmath>
#include <optional>
#include <utility>

#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/core/whole_steps.h"
#include "nhms/transport/session_id.h"

namespace nhms {
namespace {

double CheckedPeriod(const Plant& plant, double period_s) {
  RequireWholeTimesteps("control period", period_s, plant.timestep(), plant.source());
  return period_s;
}

// The seq of the last period that starts within [0, duration): duration / T periods in all.
std::int64_t LastSeq(double duration_s, double period_s) {
  if (duration_s <= 0) return -1;
  return RequirePeriodsIn("--duration", duration_s, period_s, "the sim's control period") - 1;
}

}  // namespace

SimNode::SimNode(Plant& plant, Transport& transport, const ChannelNames& channels, std::string mode,
                 const SimOptions& options)
    : plant_(plant),
      transport_(transport),
      channels_(channels),
      options_(options),
      session_(NewSessionId()),
      last_seq_(LastSeq(options.duration_s, CheckedPeriod(plant, options.period_s))),
      gate_(plant.parameters().u_max, session_, options.takeover_after),
      commands_(transport, channels.command,
                [this](const command_t& command) {
                  const CommandVerdict verdict =
                      gate_.Judge(command, std::chrono::steady_clock::now());
                  if (verdict == CommandVerdict::kUnpaired) NameUnpaired(command);
                  if (on_command_) on_command_(command, verdict);
                }),
      sensor_channel_(transport, channels.sensor,
                      [this](const sensor_t& sensor) { OnOwnChannelSensor(sensor); }) {
  commands_.OnUnauthenticated([this](const std::string& channel, const command_t& command) {
    unauthenticated_.Refused(channel, command);
  });
  // Before the start, a sensor of another key still means another sim on these channels.
  sensor_channel_.OnUnauthenticated([this](const std::string& channel, const sensor_t& sensor) {
    if (started_) {
      unauthenticated_.Refused(channel, sensor);
    } else {
      other_sim_heard_ = sensor;
      ++other_sim_sensors_;
    }
  });
  if (options_.status_every < 1) {
    throw InputError("status interval must be at least one period (got " +
                     std::to_string(options_.status_every) + ")");
  }
  mode_ = std::move(mode);
}

void SimNode::RefuseIfAnotherSimIsLive(std::chrono::milliseconds listen) {
  // Heard already, before the listening: counted by the node's own subscription.
  std::optional<sensor_t> other;
  if (other_sim_sensors_ == 0) {
    other = HearAnotherSim(
        transport_, channels_.sensor,
        [this](const sensor_t& m) { return m.sim_session == session_; }, listen);
  } else {
    other = other_sim_heard_;
  }
  if (!other) return;
  throw InputError(DescribeLiveSim(channels_.sensor, *other) +
                   ": refusing to start a second sim on these channels (--channel-prefix)");
}

void SimNode::PublishReferences(ReferencePublisher* publisher) {
  references_ = publisher;
  if (publisher == nullptr) return;
  publisher->OnUnauthenticatedSetpoint(
      [this](const std::string& channel, const setpoint_t& setpoint) {
        unauthenticated_.Refused(channel, setpoint);
      });
}

void SimNode::OnOwnChannelSensor(const sensor_t& sensor) {
  if (sensor.sim_session == session_) return;  // our own, looped back
  ++other_sim_sensors_;
  other_sim_heard_ = sensor;
  if (started_ && sensor.sim_session != other_sim_named_ && other_sim_lines_.Take()) {
    PrintNotice(channels_.sensor + ": another sim publishes here too (" +
                DescribeSession(sensor.sim_session) + "): counted, ignored" +
                other_sim_lines_.LeftOutNote());
  }
  other_sim_named_ = sensor.sim_session;
}

void SimNode::NameUnpaired(const command_t& command) {
  unpaired_controller_ =
      command.controller + " (" + DescribeSession(command.controller_session) + ")";
  if (command.controller_session == unpaired_named_) return;
  unpaired_named_ = command.controller_session;
  if (!unpaired_lines_.Take()) return;
  PrintNotice(channels_.command + ": refusing the commands of controller " + unpaired_controller_ +
              ": this sim obeys " + DescribeSession(gate_.partner()) +
              unpaired_lines_.LeftOutNote());
}

void SimNode::StampSessions() {
  gate_.ReleaseSilentPartner(std::chrono::steady_clock::now());
  sensor_.sim_session = session_;
  sensor_.controller_session = gate_.partner();
}

void SimNode::Start(const ProtocolCounts* protocol) {
  plant_.Reset();
  gate_.Reset();
  counts_ = {};
  protocol_ = protocol;
  unpaired_controller_.clear();
  if (references_ != nullptr) references_->Reset();
  other_sim_sensors_ = 0;
  started_ = true;
  seq_ = 0;
  last_applied_seq_ = -1;
  start_ = std::chrono::steady_clock::now();
}

void SimNode::PublishSensor() {
  sensor_ = ToSensorMessage(plant_.Sense(), seq_);
  StampSessions();
  gate_.SensorPublished(seq_);
  if (references_ != nullptr) references_->Publish(seq_, sensor_.t, session_);
  transport_.Publish(channels_.sensor, sensor_);
  transport_.Publish(channels_.plant_state, ToPlantStateMessage(plant_.Truth(), seq_));
  ++counts_.sensors_sent;
  if (seq_ % options_.status_every == 0) PublishStatus();
}

void SimNode::RepeatSensor() {
  StampSessions();
  if (references_ != nullptr) references_->Repeat();
  transport_.Publish(channels_.sensor, sensor_);
  ++counts_.sensors_sent;
  ++counts_.sensor_repeats;
  // A controller that started late or lost it learns u_max and the period before it answers.
  PublishStatus();
}

void SimNode::Advance(const command_t* command) {
  if (command != nullptr && command->seq != last_applied_seq_) {
    ++counts_.commands_applied;
    last_applied_seq_ = command->seq;
  }
  if (options_.ideal_inner_loop) {
    counts_.u_applied = 0;
    counts_.p_l_applied = command != nullptr ? command->p_l_desired : 0.0;
    plant_.AdvanceLoadPressure(counts_.p_l_applied, options_.period_s);
  } else {
    counts_.u_applied = command != nullptr ? command->u : 0.0;
    counts_.p_l_applied = 0;
    plant_.AdvanceVoltage(counts_.u_applied, options_.period_s);
  }
  ++counts_.steps;
  ++seq_;
}

std::int64_t SimNode::RunToFinalStatus(const std::function<void()>& protocol) {
  try {
    protocol();
  } catch (...) {
    PublishStatus(/*finished=*/true);
    throw;
  }
  PublishStatus(/*finished=*/true);
  return counts_.steps;
}

void SimNode::PublishStatus(bool finished) {
  sim_status_t status{};
  status.utime = ToUtime(plant_.time());
  status.mode = mode_;
  status.ideal_inner_loop = options_.ideal_inner_loop;
  status.finished = finished;
  status.steps = counts_.steps;
  status.sensors_sent = counts_.sensors_sent;
  status.sensor_repeats = counts_.sensor_repeats;
  status.commands_applied = counts_.commands_applied;
  status.u_applied = counts_.u_applied;
  status.p_l_applied = counts_.p_l_applied;
  if (protocol_ != nullptr) {
    status.commands_missing = protocol_->commands_missing;
    status.watchdog_active = protocol_->watchdog_active;
    status.watchdog_trips = protocol_->watchdog_trips;
  }
  const CommandCounts& counts = gate_.counts();
  status.commands_received = counts.received;
  status.commands_late = counts.late;
  status.commands_stale = counts.stale;
  status.commands_out_of_order = counts.out_of_order;
  status.commands_foreign = counts.foreign;
  status.commands_non_finite = counts.non_finite;
  status.commands_out_of_range = counts.out_of_range;
  status.commands_undecodable = commands_.undecodable_count();
  status.sim_session = session_;
  status.controller_session = gate_.partner();
  status.commands_unpaired = counts.unpaired;
  status.unpaired_controller = unpaired_controller_;
  status.commands_for_other_sim = counts.for_other_sim;
  status.sensors_other_sim = other_sim_sensors_;
  status.u_max = plant_.parameters().u_max;
  status.stroke = plant_.parameters().stroke;
  status.control_period = options_.period_s;
  status.insecure = !transport_.authenticated();
  status.commands_unauthenticated = commands_.unauthenticated_count();
  status.sensors_unauthenticated = sensor_channel_.unauthenticated_count();
  status.setpoints_unauthenticated =
      references_ != nullptr ? references_->setpoints_unauthenticated() : 0;
  status.unauthenticated_sender = unauthenticated_.newest();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  status.realtime_factor = wall_s > 0 ? plant_.time() / wall_s : 0.0;
  transport_.Publish(channels_.sim_status, status);
}

}  // namespace nhms
