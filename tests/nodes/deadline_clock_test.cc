// The realtime sim's pacing (nodes/deadline_clock.h): the k-th deadline is start + k * period
// computed afresh, so it never drifts; SleepUntil never returns before its deadline, returns at
// once for one passed, and sleeps on through a signal. The clock has no injection: the sleeps run
// on the steady clock and assert only "not before" and "not a whole second late" (what the
// realtime rig's periods look like under load is the wall_clock tests' business).
#include "nhms/nodes/deadline_clock.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>

#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>

namespace nhms {
namespace {

using Clock = DeadlineClock::Clock;
using std::chrono::nanoseconds;
using namespace std::chrono_literals;

TEST(DeadlineClock, TheKthDeadlineIsStartPlusKPeriods) {
  const Clock::time_point start = Clock::now();
  const DeadlineClock clock(0.005, start);
  EXPECT_EQ(clock.deadline(0), start);
  EXPECT_EQ(clock.deadline(1) - start, nanoseconds(5'000'000));
  EXPECT_EQ(clock.deadline(200) - start, 1s);
  // A day of 200 Hz: still whole periods, to the nanosecond.
  EXPECT_EQ(clock.deadline(17'280'000) - start, 86'400s);
  // Before the start, for a loop that counts from a negative k.
  EXPECT_EQ(clock.deadline(-3) - start, nanoseconds(-15'000'000));
}

// A period that is no whole number of nanoseconds: each deadline is the nearest nanosecond to
// k T, not a sum of rounded periods (which would be 1/3 ns per period off, 0.33 ms after 1e6).
TEST(DeadlineClock, DeadlinesDoNotDriftWithAPeriodOffTheNanosecondGrid) {
  const Clock::time_point start{};
  const double period = 1.0 / 3.0 * 1e-3;  // 333333.33... ns
  const DeadlineClock clock(period, start);
  EXPECT_EQ(clock.deadline(1) - start, nanoseconds(333'333));
  EXPECT_EQ(clock.deadline(2) - start, nanoseconds(666'667));
  EXPECT_EQ(clock.deadline(3) - start, nanoseconds(1'000'000));
  EXPECT_EQ(clock.deadline(3'000'000) - start, 1000s);
  // Each period is 333333 or 333334 ns: never two steps the same way off.
  for (std::int64_t k = 1'000'000; k < 1'000'100; ++k) {
    const auto step = (clock.deadline(k + 1) - clock.deadline(k)).count();
    EXPECT_TRUE(step == 333'333 || step == 333'334) << "k " << k << ": " << step;
    const double exact_ns = static_cast<double>(k) * period * 1e9;
    EXPECT_LE(std::fabs(static_cast<double>((clock.deadline(k) - start).count()) - exact_ns), 0.5)
        << "k " << k;
  }
}

TEST(DeadlineClock, SleepUntilNeverReturnsBeforeItsDeadline) {
  const DeadlineClock clock(0.002, Clock::now());
  for (std::int64_t k = 1; k <= 10; ++k) {
    DeadlineClock::SleepUntil(clock.deadline(k));
    EXPECT_GE(Clock::now(), clock.deadline(k)) << "k " << k;
  }
  // Ten periods of 2 ms from the start: at least 20 ms have passed, and far less than a second.
  EXPECT_LT(Clock::now(), clock.deadline(10) + 1s);
}

// An overrun: the deadline has passed, the loop catches up without sleeping a period it is late.
TEST(DeadlineClock, SleepUntilAPassedDeadlineReturnsAtOnce) {
  const Clock::time_point start = Clock::now();
  const Clock::time_point long_ago = start - 10s;
  DeadlineClock::SleepUntil(long_ago);
  DeadlineClock::SleepUntil(start);
  // Not the 10 s it would be if the call slept a relative span.
  EXPECT_LT(Clock::now() - start, 1s);
}

std::atomic<int> signals_handled{0};
void CountSignal(int) { ++signals_handled; }

// A signal whose handler returns interrupts clock_nanosleep (EINTR): the sleep goes on to its
// absolute deadline.
TEST(DeadlineClock, SleepUntilSleepsOnThroughASignal) {
  struct sigaction action {};
  action.sa_handler = CountSignal;  // no SA_RESTART: the sleep sees EINTR
  struct sigaction previous {};
  ASSERT_EQ(sigaction(SIGUSR1, &action, &previous), 0);
  signals_handled = 0;
  const pthread_t sleeper = pthread_self();
  const Clock::time_point deadline = Clock::now() + 300ms;
  std::thread interrupter([&] {
    for (int i = 0; i < 5; ++i) {
      std::this_thread::sleep_for(20ms);
      pthread_kill(sleeper, SIGUSR1);
    }
  });
  DeadlineClock::SleepUntil(deadline);
  const Clock::time_point woke = Clock::now();
  const int during_sleep = signals_handled;
  interrupter.join();
  sigaction(SIGUSR1, &previous, nullptr);
  EXPECT_GE(woke, deadline);
  if (during_sleep == 0) GTEST_SKIP() << "no signal arrived during the 300 ms sleep";
}

}  // namespace
}  // namespace nhms
