#include "nhms/monitor/progress_line.h"

#include <algorithm>
#include <cmath>

#include <unistd.h>

namespace nhms {
namespace {

constexpr int kBarWidth = 30;
constexpr std::chrono::milliseconds kRedrawPeriod(100);

}  // namespace

ProgressLine::ProgressLine(std::FILE* stream, bool enabled)
    : stream_(stream), active_(enabled && isatty(fileno(stream)) == 1) {}

ProgressLine::~ProgressLine() { Clear(); }

void ProgressLine::Update(const std::string& label, int index, int count, double fraction) {
  if (!active_) return;
  fraction = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::string bar(static_cast<std::size_t>(kBarWidth), ' ');
  std::fill_n(bar.begin(), filled, '=');
  if (filled < kBarWidth) bar[static_cast<std::size_t>(filled)] = '>';
  char line[256];
  std::snprintf(line, sizeof(line), "%s %d/%d [%s] %3d%%", label.c_str(), index, count, bar.c_str(),
                static_cast<int>(fraction * 100));
  const auto now = std::chrono::steady_clock::now();
  const bool same_task = !shown_.empty() && index == shown_index_;
  if (shown_ == line || (same_task && fraction < 1 && now - drawn_at_ < kRedrawPeriod)) return;
  shown_ = line;
  shown_index_ = index;
  drawn_at_ = now;
  std::fprintf(stream_, "\r\033[K%s", line);
  std::fflush(stream_);
}

void ProgressLine::Clear() {
  if (!active_ || shown_.empty()) return;
  std::fprintf(stream_, "\r\033[K");
  std::fflush(stream_);
  shown_.clear();
}

}  // namespace nhms
