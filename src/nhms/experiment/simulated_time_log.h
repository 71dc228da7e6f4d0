#pragma once
// Writes in-process closed loops (closed_loop.h) to an LCM event log, every message the two ends
// publish, so `nhms-run --log` gives one log format whichever the transport, and nhms-report
// reads either. The log's clock is simulation time, the runs of one log laid end to end (the
// second run's events follow the first's), so lcm-logplayer replays it at the pace it was
// simulated.

#include <cstdint>
#include <functional>

#include "nhms/transport/event_log_writer.h"
#include "nhms/transport/raw_subscription.h"

namespace nhms {

class SimulatedTimeLog {
 public:
  explicit SimulatedTimeLog(EventLogWriter& log) : log_(log) {}

  // The next run's ClosedLoopOptions::on_message.
  std::function<void(const RawMessage&, double t_s)> Tap();
  // The run is over: the next starts where it ended. Flushes the file.
  void EndRun();

 private:
  EventLogWriter& log_;
  std::int64_t run_start_us_ = 0;  // on the log's clock
  std::int64_t last_us_ = 0;       // the newest event's time, on the log's clock
};

}  // namespace nhms
