#include "nhms/nodes/deadline_clock.h"

#include <cerrno>
#include <cmath>

#include <time.h>

namespace nhms {

DeadlineClock::DeadlineClock(double period_s, Clock::time_point start)
    : start_(start), period_s_(period_s) {}

DeadlineClock::Clock::time_point DeadlineClock::deadline(std::int64_t k) const {
  return start_ + std::chrono::nanoseconds(std::llround(static_cast<double>(k) * period_s_ * 1e9));
}

void DeadlineClock::SleepUntil(Clock::time_point t) {
  static_assert(Clock::is_steady);
  const auto since_epoch =
      std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
  timespec target{};
  target.tv_sec = static_cast<time_t>(since_epoch / 1'000'000'000);
  target.tv_nsec = static_cast<long>(since_epoch % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &target, nullptr) == EINTR) {
  }
}

}  // namespace nhms
