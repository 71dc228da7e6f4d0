#include "nhms/experiment/closed_loop_recorder.h"

#include "nhms/transport/messages.h"

namespace nhms {

ClosedLoopRecorder::ClosedLoopRecorder(EventLogWriter& log, const ChannelNames& channels,
                                       double u_max, double stroke)
    : log_(log), channels_(channels), u_max_(u_max), stroke_(stroke) {}

void ClosedLoopRecorder::BeginRun(const std::string& controller, bool ideal_inner_loop) {
  if (periods_ > 0) run_start_us_ += last_utime_ + period_us_;
  controller_ = controller;
  ideal_inner_loop_ = ideal_inner_loop;
  periods_ = 0;
  last_utime_ = 0;
  period_us_ = 0;
  u_applied_ = 0;
  p_l_applied_ = 0;
  wall_start_ = std::chrono::steady_clock::now();
}

void ClosedLoopRecorder::Record(const ClosedLoopStep& step) {
  const sensor_t sensor = ToSensorMessage(step.sensor, step.k);
  if (periods_ > 0) period_us_ = sensor.utime - last_utime_;
  last_utime_ = sensor.utime;

  log_.Write(channels_.sensor, Stamp(sensor.utime), sensor);
  log_.Write(channels_.plant_state, Stamp(sensor.utime), ToPlantStateMessage(step.plant, step.k));
  if (periods_ % kStatusEveryPeriods == 0) WriteStatus(sensor.utime, false);
  log_.Write(channels_.command, Stamp(sensor.utime),
             ToCommandMessage(step.output, sensor, controller_));
  log_.Write(channels_.controller_state, Stamp(sensor.utime),
             ToControllerStateMessage(step.controller, step.k, controller_));
  ++periods_;
  u_applied_ = ideal_inner_loop_ ? 0.0 : step.output.u;
  p_l_applied_ = ideal_inner_loop_ ? step.output.p_l_desired : 0.0;
}

void ClosedLoopRecorder::EndRun() {
  WriteStatus(last_utime_ + period_us_, true);
  log_.Flush();
}

// Counted as the lockstep sim counts when it publishes: after sensor k, k periods simulated and
// answered, k + 1 sensors sent, the valve holding command k - 1; finished: all n periods done.
void ClosedLoopRecorder::WriteStatus(std::int64_t utime, bool finished) {
  sim_status_t status{};
  status.utime = utime;
  status.mode = "lockstep";
  status.ideal_inner_loop = ideal_inner_loop_;
  status.u_max = u_max_;
  status.stroke = stroke_;
  status.finished = finished;
  status.steps = periods_;
  status.sensors_sent = periods_ + (finished ? 0 : 1);
  status.commands_received = periods_;
  status.commands_applied = periods_;
  status.u_applied = u_applied_;
  status.p_l_applied = p_l_applied_;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  status.realtime_factor = wall_s > 0 ? utime * 1e-6 / wall_s : 0.0;
  log_.Write(channels_.sim_status, Stamp(utime), status);
}

}  // namespace nhms
