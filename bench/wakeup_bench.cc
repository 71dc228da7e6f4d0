// nhms-bench-wakeup: what the machine gives a SCHED_FIFO thread, without nhms or LCM: a thread
// that sleeps to absolute 5 ms deadlines as nhms-sim does (clock_nanosleep, TIMER_ABSTIME), for
// --seconds, and how late it wakes; meanwhile the steal time the hypervisor took from the
// machine's CPUs (/proc/stat). scripts/realtime-bench runs it beside each rig: a rig period can
// go without its command only when a wake-up somewhere in the loop comes this late.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/nodes/deadline_clock.h"
#include "nhms/nodes/realtime_priority.h"

namespace {

using Clock = nhms::DeadlineClock::Clock;

// The machine's steal time so far, s (the 8th number of /proc/stat's "cpu" line, in USER_HZ).
double StealSeconds() {
  std::ifstream stat("/proc/stat");
  std::string cpu;
  long long ticks[8] = {};
  stat >> cpu;
  for (long long& t : ticks) stat >> t;
  if (!stat || cpu != "cpu") throw nhms::RuntimeFault("/proc/stat: no cpu line");
  return static_cast<double>(ticks[7]) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double QuantileMs(const std::vector<double>& sorted_ms, double q) {
  if (sorted_ms.empty()) return 0.0;
  return sorted_ms[std::min(sorted_ms.size() - 1, static_cast<std::size_t>(q * sorted_ms.size()))];
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-bench-wakeup", [&] {
    double seconds = 60;
    int priority = 0;
    CLI::App app{
        "nhms-bench-wakeup: wake-up lateness of a 200 Hz SCHED_FIFO sleeper, and steal "
        "time"};
    app.add_option("--seconds", seconds, "wall time, s")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--realtime-priority", priority, "SCHED_FIFO priority (0: an ordinary thread)")
        ->capture_default_str();
    nhms::ParseCommandLine(app, argc, argv);
    if (priority > 0) nhms::EnterRealtimePriority(priority);

    constexpr double kPeriodS = 0.005;
    const auto periods = static_cast<std::int64_t>(seconds / kPeriodS);
    std::vector<double> late_ms;
    late_ms.reserve(static_cast<std::size_t>(periods));
    const double steal_before = StealSeconds();
    const nhms::DeadlineClock clock(kPeriodS, Clock::now());
    for (std::int64_t k = 1; k <= periods; ++k) {
      const Clock::time_point deadline = clock.deadline(k);
      nhms::DeadlineClock::SleepUntil(deadline);
      late_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - deadline).count());
    }
    const double steal_s = StealSeconds() - steal_before;
    std::sort(late_ms.begin(), late_ms.end());
    const auto over = [&](double ms) {
      return late_ms.end() - std::upper_bound(late_ms.begin(), late_ms.end(), ms);
    };
    std::printf(
        "  wake-up lateness, bare SCHED_FIFO %d sleeper (%zu periods)   median %7.3f ms   "
        "p99 %7.3f ms   max %7.3f ms   > 1 ms: %td   > 4.5 ms: %td   steal time %.2f s\n",
        priority, late_ms.size(), QuantileMs(late_ms, 0.5), QuantileMs(late_ms, 0.99),
        late_ms.empty() ? 0.0 : late_ms.back(), over(1.0), over(4.5), steal_s);
    return nhms::kExitOk;
  });
}
