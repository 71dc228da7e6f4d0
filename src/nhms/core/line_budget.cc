#include "nhms/core/line_budget.h"

namespace nhms {

LineBudget::LineBudget(int lines, std::chrono::steady_clock::duration window)
    : lines_(lines), window_(window) {}

bool LineBudget::Take(std::chrono::steady_clock::time_point now) {
  if (used_ == 0 || now - window_start_ >= window_) {
    window_start_ = now;
    used_ = 0;
  }
  if (used_ < lines_) {
    ++used_;
    return true;
  }
  ++left_out_;
  ++left_out_total_;
  return false;
}

std::string LineBudget::LeftOutNote() {
  if (left_out_ == 0) return "";
  std::string note = " (" + std::to_string(left_out_) + " more left out since the last)";
  left_out_ = 0;
  return note;
}

}  // namespace nhms
