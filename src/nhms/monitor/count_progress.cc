#include "nhms/monitor/count_progress.h"

#include <cmath>
#include <utility>

#include <unistd.h>

#include "nhms/core/message_text.h"

namespace nhms {
namespace {

constexpr std::chrono::milliseconds kRedrawPeriod(100);  // on a terminal
constexpr std::chrono::seconds kLinePeriod(1);           // lines of their own

}  // namespace

CountProgress::CountProgress(std::FILE* stream, std::string label, std::string unit,
                             std::size_t total, bool force)
    : stream_(stream),
      label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      in_place_(isatty(fileno(stream)) == 1),
      start_(Clock::now()) {
  shown_ = in_place_ || force;
}

CountProgress::~CountProgress() {
  if (shown_ && in_place_ && drawn_) {
    std::fprintf(stream_, "\r\033[K");
    std::fflush(stream_);
  }
}

std::string CountProgress::Line(std::size_t done, std::chrono::duration<double> elapsed) const {
  std::string line =
      label_ + ": " + std::to_string(done) + "/" + std::to_string(total_) + " " + unit_;
  const double seconds = elapsed.count();
  if (done == 0 || !(seconds > 0)) return line;
  const double rate = static_cast<double>(done) / seconds;  // per s
  line += ", " + FormatNumber(rate, 3) + " " + unit_ + "/s";
  if (done < total_) {
    const double left = static_cast<double>(total_ - done) / rate;
    line += ", " + FormatNumber(std::ceil(left), 6) + " s left";
  } else {
    line += ", done in " + FormatNumber(seconds, 3) + " s";
  }
  return line;
}

void CountProgress::Done(Clock::time_point now) {
  if (!shown_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  const bool last = done_ == total_;
  if (drawn_ && !last && now - drawn_at_ < (in_place_ ? kRedrawPeriod : kLinePeriod)) return;
  const std::string line = Line(done_, now - start_);
  if (in_place_) {
    std::fprintf(stream_, "\r\033[K%s", line.c_str());
  } else {
    std::fprintf(stream_, "%s\n", line.c_str());
  }
  std::fflush(stream_);
  drawn_ = true;
  drawn_at_ = now;
}

}  // namespace nhms
