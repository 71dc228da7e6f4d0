#include "nhms/control/figures_of_merit.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"

namespace nhms {

std::vector<TimeWindow> PaperWindows() { return {{"0-9", 0.0, 9.0}, {"9-11", 9.0, 11.0}}; }

std::vector<TimeWindow> WholeRunWindow(double duration_s) {
  return {{"0-" + FormatNumber(duration_s, 6), 0.0, duration_s}};
}

namespace {

// Whether `text` is exactly one finite number >= 0, written without a sign.
bool ParseSeconds(const std::string& text, double* seconds) {
  if (text.empty() || text.front() == '+' || text.front() == '-' ||
      std::isspace(static_cast<unsigned char>(text.front()))) {
    return false;
  }
  char* end = nullptr;
  *seconds = std::strtod(text.c_str(), &end);
  return *end == '\0' && std::isfinite(*seconds) && *seconds >= 0.0;
}

}  // namespace

std::vector<TimeWindow> ParseTimeWindows(const std::string& text, const std::string& flag) {
  std::vector<TimeWindow> windows;
  std::set<std::string> labels;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string label = text.substr(begin, comma == std::string::npos ? comma : comma - begin);
    const auto fail = [&](const std::string& why) {
      throw InputError(flag + " '" + text + "': window '" + label + "' " + why);
    };
    const std::size_t dash = label.find('-');
    TimeWindow w{label, 0.0, 0.0};
    if (dash == std::string::npos || !ParseSeconds(label.substr(0, dash), &w.begin_s) ||
        !ParseSeconds(label.substr(dash + 1), &w.end_s)) {
      fail("is not A-B (seconds, A >= 0)");
    }
    if (!(w.begin_s < w.end_s)) fail("must end after it begins");
    if (!labels.insert(label).second) fail("appears twice");
    windows.push_back(w);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return windows;
}

FiguresOfMerit::FiguresOfMerit(std::vector<TimeWindow> windows)
    : windows_(std::move(windows)), sums_(windows_.size()) {}

void FiguresOfMerit::Add(double t, double error) {
  for (std::size_t i = 0; i < windows_.size(); ++i) {
    if (t < windows_[i].begin_s || t >= windows_[i].end_s) continue;
    Sums& s = sums_[i];
    const double magnitude = std::fabs(error);
    s.abs += magnitude;
    s.sum += error;
    s.sq += error * error;
    if (magnitude > s.max) s.max = magnitude;
    ++s.n;
  }
}

std::vector<std::pair<TimeWindow, WindowMetrics>> FiguresOfMerit::Result() const {
  std::vector<std::pair<TimeWindow, WindowMetrics>> result;
  for (std::size_t i = 0; i < windows_.size(); ++i) {
    const Sums& s = sums_[i];
    WindowMetrics m;
    m.samples = s.n;
    if (s.n > 0) {
      const double n = static_cast<double>(s.n);
      m.mpa = s.abs / n;
      m.apa = std::fabs(s.sum / n);
      m.rms = std::sqrt(s.sq / n);
      m.max = s.max;
    }
    result.emplace_back(windows_[i], m);
  }
  return result;
}

}  // namespace nhms
