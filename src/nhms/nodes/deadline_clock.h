#pragma once
// Absolute deadlines for a periodic loop: the k-th is start + k * period, computed afresh each
// time, so the pacing never drifts however late one period runs. Sleeps with clock_nanosleep on
// CLOCK_MONOTONIC (steady_clock's clock) and TIMER_ABSTIME.

#include <chrono>
#include <cstdint>

namespace nhms {

class DeadlineClock {
 public:
  using Clock = std::chrono::steady_clock;

  // period_s: wall-clock s per period (> 0).
  DeadlineClock(double period_s, Clock::time_point start);

  Clock::time_point deadline(std::int64_t k) const;

  // Returns at `t` (at once if it has passed).
  static void SleepUntil(Clock::time_point t);

 private:
  Clock::time_point start_;
  double period_s_;
};

}  // namespace nhms
