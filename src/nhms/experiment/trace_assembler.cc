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

void TraceAssembler::AddSimStatus(const sim_status_t& message) {
  if (epochs_.size() <= sensor_stream_.epoch) epochs_.resize(sensor_stream_.epoch + 1);
  epochs_[sensor_stream_.epoch].ideal_inner_loop = message.ideal_inner_loop;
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
    for (const auto& [seq, sensor] : epoch.sensors) {
      const auto state = epoch.states.find(seq);
      if (state == epoch.states.end()) continue;
      if (!open || runs.back().controller != state->second.controller) {
        close_run();
        RunTrace& run = runs.emplace_back();
        run.controller = state->second.controller;
        run.transport = transport_;
        run.ideal_inner_loop = epoch.ideal_inner_loop;
        open = true;
      }
      runs.back().samples.push_back({sensor.sample, state->second.state});
      span.Add(sensor.receive_utime);
      span.Add(state->second.receive_utime);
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
    for (const auto& [seq, sensor] : epoch.sensors) unpaired += epoch.states.count(seq) == 0;
    for (const auto& [seq, state] : epoch.states) unpaired += epoch.sensors.count(seq) == 0;
  }
  return unpaired;
}

}  // namespace nhms
