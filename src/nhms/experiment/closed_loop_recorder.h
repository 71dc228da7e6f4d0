#pragma once
// Records an in-process closed loop as the LCM log the two processes would have produced: per
// period the sim's sensor and plant state (and, every few periods, its status), then the
// controller's command and state, on the experiment's channels. So `nhms-run --log` gives one log
// format whichever the transport, and nhms-report reads either.
//
// The log's clock is simulation time, the runs of one log laid end to end (the second run's
// events follow the first's), so lcm-logplayer replays it at the pace it was simulated.

#include <chrono>
#include <cstdint>
#include <string>

#include "nhms/experiment/closed_loop.h"
#include "nhms/transport/event_log_writer.h"
#include "nhms/transport/channel_names.h"

namespace nhms {

class ClosedLoopRecorder {
 public:
  // How often the sim's status goes out, in control periods from seq 0: as nhms-sim publishes
  // it (SimOptions::status_every).
  static constexpr std::int64_t kStatusEveryPeriods = 10;

  // u_max (V) and stroke (m): the plant's, carried in each status as nhms-sim carries them (a
  // log's reader learns the valve's range there).
  ClosedLoopRecorder(EventLogWriter& log, const ChannelNames& channels, double u_max,
                     double stroke);

  // A new run: the sim starting over at seq 0 with this controller answering.
  void BeginRun(const std::string& controller, bool ideal_inner_loop);
  // One period; pass as ClosedLoopOptions::on_step.
  void Record(const ClosedLoopStep& step);
  // The sim's last status of the run (finished = true).
  void EndRun();

 private:
  std::int64_t Stamp(std::int64_t utime) const { return run_start_us_ + utime; }
  void WriteStatus(std::int64_t utime, bool finished);

  EventLogWriter& log_;
  ChannelNames channels_;
  std::string controller_;
  bool ideal_inner_loop_ = false;
  double u_max_;
  double stroke_;
  std::int64_t run_start_us_ = 0;  // on the log's clock
  std::int64_t periods_ = 0;       // recorded in this run
  std::int64_t last_utime_ = 0;
  std::int64_t period_us_ = 0;
  double u_applied_ = 0;      // V, the command the valve holds
  double p_l_applied_ = 0;    // Pa, ideal inner loop
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace nhms
