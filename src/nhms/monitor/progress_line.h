#pragma once
// A one-line progress bar on a terminal, redrawn in place ("casc-lugre 2/3 [=====>    ]  45%"),
// for long runs. Quiet unless its stream is a terminal, so logs and pipes stay clean.

#include <chrono>
#include <cstdio>
#include <string>

namespace nhms {

class ProgressLine {
 public:
  // enabled: the caller's choice (e.g. off with --json); the line is drawn only if it holds and
  // `stream` is a terminal.
  ProgressLine(std::FILE* stream, bool enabled);
  ~ProgressLine();  // clears the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool active() const { return active_; }

  // Task `index` (from 1) of `count`, `label` its name, fraction in [0, 1] of it done. Redraws
  // when the line changes, at most every 100 ms within one task (always on a new task or 100 %).
  void Update(const std::string& label, int index, int count, double fraction);
  void Clear();

 private:
  std::FILE* stream_;
  bool active_;
  std::string shown_;  // the line on screen, "" when clear
  int shown_index_ = 0;
  std::chrono::steady_clock::time_point drawn_at_;
};

}  // namespace nhms
