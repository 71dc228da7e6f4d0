#include "nhms/nodes/sim_node.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "nhms/core/errors.h"
#include "nhms/transport/session_id.h"

namespace nhms {
namespace {

double CheckedPeriod(const Plant& plant, double period_s) {
  const double h = plant.timestep();
  const double steps = std::round(period_s / h);
  if (!std::isfinite(period_s) || steps < 1 || std::fabs(steps * h - period_s) > 1e-6 * h) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "control period %.9g s (rate %.9g Hz) is not a whole number of the model's "
                  "MuJoCo timesteps (%.9g s)",
                  period_s, 1 / period_s, h);
    throw InputError(text);
  }
  return period_s;
}

// The seq of the last period that starts within [0, duration): duration / T periods in all.
std::int64_t LastSeq(double duration_s, double period_s) {
  if (duration_s <= 0) return -1;
  const std::int64_t periods = std::llround(duration_s / period_s);
  if (periods < 1) {
    throw InputError("--duration " + std::to_string(duration_s) +
                     " s is shorter than one control period");
  }
  return periods - 1;
}

}  // namespace

SimNode::SimNode(Plant& plant, Transport& transport, const ChannelNames& channels,
                 std::string mode, const SimOptions& options)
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
  if (options_.status_every < 1) {
    throw InputError("status interval must be at least one period (got " +
                     std::to_string(options_.status_every) + ")");
  }
  status_.mode = std::move(mode);
}

void SimNode::RefuseIfAnotherSimIsLive(std::chrono::milliseconds listen) {
  const auto end = std::chrono::steady_clock::now() + listen;
  transport_.HandleUntil(
      [&] { return other_sim_sensors_ > 0 || std::chrono::steady_clock::now() >= end; },
      listen + std::chrono::milliseconds(1));
  if (other_sim_sensors_ == 0) return;
  const sensor_t& other = sensor_channel_.latest();
  throw InputError(channels_.sensor + ": another sim publishes there (" +
                   DescribeSession(other.sim_session) +
                   (other.controller_session != 0
                        ? ", paired with the controller " + DescribeSession(other.controller_session)
                        : std::string(", no controller")) +
                   "): refusing to start a second sim on these channels (--channel-prefix)");
}

void SimNode::OnOwnChannelSensor(const sensor_t& sensor) {
  if (sensor.sim_session == session_) return;  // our own, looped back
  ++other_sim_sensors_;
  if (started_ && sensor.sim_session != other_sim_named_) {
    std::fprintf(stderr, "nhms-sim: %s: another sim publishes here too (%s): counted, ignored\n",
                 channels_.sensor.c_str(), DescribeSession(sensor.sim_session).c_str());
  }
  other_sim_named_ = sensor.sim_session;
}

void SimNode::NameUnpaired(const command_t& command) {
  status_.unpaired_controller =
      command.controller + " (" + DescribeSession(command.controller_session) + ")";
  if (command.controller_session == unpaired_named_) return;
  unpaired_named_ = command.controller_session;
  std::fprintf(stderr,
               "nhms-sim: %s: refusing the commands of controller %s: this sim obeys %s\n",
               channels_.command.c_str(), status_.unpaired_controller.c_str(),
               DescribeSession(gate_.partner()).c_str());
}

void SimNode::StampSessions() {
  gate_.ReleaseSilentPartner(std::chrono::steady_clock::now());
  sensor_.sim_session = session_;
  sensor_.controller_session = gate_.partner();
}

void SimNode::Start() {
  plant_.Reset();
  gate_.Reset();
  const std::string mode = status_.mode;
  status_ = {};
  status_.mode = mode;
  status_.ideal_inner_loop = options_.ideal_inner_loop;
  status_.sim_session = session_;
  status_.u_max = plant_.parameters().u_max;
  status_.stroke = plant_.parameters().stroke;
  status_.control_period = options_.period_s;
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
  ++status_.sensors_sent;
  if (seq_ % options_.status_every == 0) PublishStatus();
}

void SimNode::RepeatSensor() {
  StampSessions();
  if (references_ != nullptr) references_->Repeat();
  transport_.Publish(channels_.sensor, sensor_);
  ++status_.sensors_sent;
  ++status_.sensor_repeats;
  // A controller that started late or lost it learns u_max and the period before it answers.
  PublishStatus();
}

void SimNode::Advance(const command_t* command) {
  if (command != nullptr && command->seq != last_applied_seq_) {
    ++status_.commands_applied;
    last_applied_seq_ = command->seq;
  }
  if (options_.ideal_inner_loop) {
    status_.u_applied = 0;
    status_.p_l_applied = command != nullptr ? command->p_l_desired : 0.0;
    plant_.AdvanceLoadPressure(status_.p_l_applied, options_.period_s);
  } else {
    status_.u_applied = command != nullptr ? command->u : 0.0;
    status_.p_l_applied = 0;
    plant_.AdvanceVoltage(status_.u_applied, options_.period_s);
  }
  ++status_.steps;
  ++seq_;
}

void SimNode::PublishStatus(bool finished) {
  const CommandCounts& counts = gate_.counts();
  status_.utime = ToUtime(plant_.time());
  status_.finished = finished;
  status_.commands_received = counts.received;
  status_.commands_late = counts.late;
  status_.commands_stale = counts.stale;
  status_.commands_out_of_order = counts.out_of_order;
  status_.commands_foreign = counts.foreign;
  status_.commands_non_finite = counts.non_finite;
  status_.commands_out_of_range = counts.out_of_range;
  status_.commands_undecodable = commands_.undecodable_count();
  status_.controller_session = gate_.partner();
  status_.commands_unpaired = counts.unpaired;
  status_.commands_for_other_sim = counts.for_other_sim;
  status_.sensors_other_sim = other_sim_sensors_;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  status_.realtime_factor = wall_s > 0 ? plant_.time() / wall_s : 0.0;
  transport_.Publish(channels_.sim_status, status_);
}

}  // namespace nhms
