#pragma once
// "nhms-sweep: 12/75 runs, 3.1 runs/s, 20 s left": how far a batch of tasks has come, for
// nhms-sweep. On a terminal the line is redrawn in place and cleared at the end; forced onto a
// stream that is not one (nhms-sweep --progress into a log) it is written as a line of its own, at
// most once a second and once at the end. Safe to call from several threads.

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <string>

namespace nhms {

class CountProgress {
 public:
  using Clock = std::chrono::steady_clock;

  // label: "nhms-sweep"; unit: "runs". Shown when `stream` is a terminal, or always with `force`.
  CountProgress(std::FILE* stream, std::string label, std::string unit, std::size_t total,
                bool force);
  ~CountProgress();  // clears a redrawn line
  CountProgress(const CountProgress&) = delete;
  CountProgress& operator=(const CountProgress&) = delete;

  bool shown() const { return shown_; }

  // One more task done, at `now`.
  void Done(Clock::time_point now = Clock::now());

  // The line for `done` of the total after `elapsed`: the rate once one is done, and the time
  // left at that rate.
  std::string Line(std::size_t done, std::chrono::duration<double> elapsed) const;

 private:
  std::FILE* stream_;
  std::string label_, unit_;
  std::size_t total_;
  bool shown_;
  bool in_place_;  // a terminal: \r redraws
  std::mutex mutex_;
  std::size_t done_ = 0;
  Clock::time_point start_;
  Clock::time_point drawn_at_{};
  bool drawn_ = false;
};

}  // namespace nhms
