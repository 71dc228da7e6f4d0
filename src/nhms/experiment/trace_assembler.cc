#include "nhms/experiment/trace_assembler.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace nhms {
namespace {

// The receive-time span of one run, in s; 0 when the times are unknown.
class WallSpan {
 public:
  void Add(std::int64_t receive_utime) {
    if (receive_utime <= 0) return;
    first_ = std::min(first_, receive_utime);
    last_ = std::max(last_, receive_utime);
  }
  double seconds() const { return last_ > first_ ? (last_ - first_) * 1e-6 : 0.0; }

 private:
  std::int64_t first_ = std::numeric_limits<std::int64_t>::max();
  std::int64_t last_ = 0;
};

}  // namespace

TraceAssembler::TraceAssembler(std::string transport) : transport_(std::move(transport)) {}

TraceAssembler::Epoch& TraceAssembler::EpochFor(StreamPosition& stream, std::int64_t seq) {
  if (seq == 0 && stream.highest_seq > 0) {
    ++stream.epoch;
    stream.highest_seq = -1;
  }
  stream.highest_seq = std::max(stream.highest_seq, seq);
  if (epochs_.size() <= stream.epoch) epochs_.resize(stream.epoch + 1);
  return epochs_[stream.epoch];
}

void TraceAssembler::AddSensor(const sensor_t& message, std::int64_t receive_utime) {
  ++stats_.sensors;
  Epoch& epoch = EpochFor(sensor_stream_, message.seq);
  const bool inserted =
      epoch.sensors.try_emplace(message.seq, StampedSensor{ToSensorSample(message), receive_utime})
          .second;
  if (!inserted) ++stats_.duplicates;
}

void TraceAssembler::AddControllerState(const controller_state_t& message,
                                        std::int64_t receive_utime) {
  ++stats_.controller_states;
  Epoch& epoch = EpochFor(state_stream_, message.seq);
  const bool inserted =
      epoch.states
          .try_emplace(message.seq,
                       StampedState{ToControllerState(message), message.controller, receive_utime})
          .second;
  if (!inserted) ++stats_.duplicates;
}

void TraceAssembler::AddCommand(const command_t& message, std::int64_t receive_utime) {
  ++stats_.commands;
  Epoch& epoch = EpochFor(command_stream_, message.seq);
  const bool inserted =
      epoch.commands
          .try_emplace(message.seq,
                       StampedCommand{ToControlOutput(message), message.controller, receive_utime})
          .second;
  if (!inserted) ++stats_.duplicates;
}

void TraceAssembler::AddReference(const reference_t& message) {
  ++stats_.references;
  Epoch& epoch = EpochFor(reference_stream_, message.seq);
  if (!epoch.references.try_emplace(message.seq, ToReference(message)).second) ++stats_.duplicates;
}

bool TraceAssembler::StateOf(const Epoch& epoch, std::int64_t seq, const SensorSample& sensor,
                             StampedState& state) {
  const auto published = epoch.states.find(seq);
  if (published != epoch.states.end()) {
    state = published->second;
    return true;
  }
  const auto command = epoch.commands.find(seq);
  const auto reference = epoch.references.find(seq);
  if (command == epoch.commands.end() || reference == epoch.references.end()) return false;
  state = StampedState{};
  state.state.t = sensor.t;
  state.state.reference = reference->second;
  state.state.z1 = sensor.y - reference->second.y;
  state.state.u = command->second.output.u;
  state.state.p_l_desired = command->second.output.p_l_desired;
  state.controller = command->second.controller;
  state.receive_utime = command->second.receive_utime;
  return true;
}

void TraceAssembler::AddSimStatus(const sim_status_t& message) {
  if (epochs_.size() <= sensor_stream_.epoch) epochs_.resize(sensor_stream_.epoch + 1);
  epochs_[sensor_stream_.epoch].ideal_inner_loop = message.ideal_inner_loop;
  epochs_[sensor_stream_.epoch].u_max = message.u_max;
  epochs_[sensor_stream_.epoch].sim_mode = message.mode;
  epochs_[sensor_stream_.epoch].status_seen = true;
  if (message.finished) epochs_[sensor_stream_.epoch].finished = true;
}

std::vector<RunTrace> TraceAssembler::Traces(std::vector<bool>* complete) const {
  std::vector<RunTrace> runs;
  if (complete != nullptr) complete->clear();
  for (const Epoch& epoch : epochs_) {
    const std::size_t first_of_epoch = runs.size();
    bool open = false;  // runs.back() is this epoch's and still taking samples
    WallSpan span;
    const auto close_run = [&] {
      if (open) runs.back().wall_time_s = span.seconds();
      span = WallSpan();
    };
    StampedState state;
    for (const auto& [seq, sensor] : epoch.sensors) {
      if (!StateOf(epoch, seq, sensor.sample, state)) continue;
      if (!open || runs.back().controller != state.controller) {
        close_run();
        RunTrace& run = runs.emplace_back();
        run.controller = state.controller;
        run.transport = transport_;
        run.ideal_inner_loop = epoch.ideal_inner_loop;
        run.u_max = epoch.u_max;
        run.sim_mode = epoch.sim_mode;
        open = true;
      }
      runs.back().samples.push_back({sensor.sample, state.state});
      span.Add(sensor.receive_utime);
      span.Add(state.receive_utime);
    }
    close_run();
    if (complete != nullptr) {
      complete->resize(runs.size(), !epoch.status_seen);
      if (epoch.finished && runs.size() > first_of_epoch) complete->back() = true;
    }
  }
  return runs;
}

std::int64_t TraceAssembler::CountUnpaired() const {
  std::int64_t unpaired = 0;
  for (const Epoch& epoch : epochs_) {
    StampedState state;
    for (const auto& [seq, sensor] : epoch.sensors) {
      unpaired += !StateOf(epoch, seq, sensor.sample, state);
    }
    for (const auto& [seq, state] : epoch.states) unpaired += epoch.sensors.count(seq) == 0;
  }
  return unpaired;
}

}  // namespace nhms
