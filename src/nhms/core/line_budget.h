#pragma once
// A bound on how many lines one kind of event writes to stderr: a flood of forged or stray
// senders (a new session each message) must not become a flood of lines. The lines over the
// budget are counted and the count said in the next line that is printed.

#include <chrono>
#include <cstdint>
#include <string>

namespace nhms {

class LineBudget {
 public:
  // At most `lines` lines per `window`.
  LineBudget(int lines, std::chrono::steady_clock::duration window);

  // Whether a line may be printed at `now`; false: it is counted as left out.
  bool Take(std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now());

  // For the line Take allowed: " (N more left out since the last)" when lines were left out
  // since the last printed one, else empty; resets the count.
  std::string LeftOutNote();

  std::int64_t left_out_total() const { return left_out_total_; }

 private:
  int lines_;
  std::chrono::steady_clock::duration window_;
  std::chrono::steady_clock::time_point window_start_{};
  int used_ = 0;
  std::int64_t left_out_ = 0;
  std::int64_t left_out_total_ = 0;
};

}  // namespace nhms
