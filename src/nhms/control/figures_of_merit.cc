#include "nhms/control/figures_of_merit.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/microseconds.h"

namespace nhms {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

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

std::string SpanLabel(const TimeSpan& span) {
  return FormatNumber(span.begin_s, 6) + "-" + FormatNumber(span.end_s, 6);
}

std::vector<TimeWindow> PaperWindows() { return {{"0-9", 0.0, 9.0}, {"9-11", 9.0, 11.0}}; }

TimeWindow WholeSpanWindow(const TimeSpan& span) {
  return {SpanLabel(span), span.begin_s, span.end_s};
}

bool Covers(const TimeSpan& span, const TimeWindow& window) {
  return Microseconds(span.begin_s) <= Microseconds(window.begin_s) &&
         Microseconds(window.end_s) <= Microseconds(span.end_s);
}

std::vector<TimeWindow> DefaultWindows(const std::vector<TimeWindow>& own, const TimeSpan& run) {
  std::vector<TimeWindow> windows;
  for (const TimeWindow& w : own) {
    if (Covers(run, w)) windows.push_back(w);
  }
  if (windows.empty()) windows.push_back(WholeSpanWindow(run));
  return windows;
}

void RequireWithinRun(const std::vector<TimeWindow>& windows, const TimeSpan& run,
                      const std::string& flag) {
  for (const TimeWindow& w : windows) {
    if (Covers(run, w)) continue;
    throw InputError(flag + ": window '" + w.label + "' reaches beyond the run, which covers " +
                     SpanLabel(run) + " s");
  }
}

std::vector<TimeWindow> WindowsOfRun(const std::vector<TimeWindow>& own,
                                     const std::optional<std::string>& requested, double duration_s,
                                     const std::string& flag) {
  const TimeSpan run{0.0, duration_s};
  if (!requested) return DefaultWindows(own, run);
  std::vector<TimeWindow> windows = ParseTimeWindows(*requested, flag);
  RequireWithinRun(windows, run, flag);
  return windows;
}

std::vector<TimeWindow> ParseTimeWindows(const std::string& text, const std::string& flag) {
  std::vector<TimeWindow> windows;
  std::set<std::string> labels;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string label =
        text.substr(begin, comma == std::string::npos ? comma : comma - begin);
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

WindowResults FiguresOfMerit::Result(const std::optional<TimeSpan>& run) const {
  WindowResults result = NotComputed(windows_);
  for (std::size_t i = 0; i < windows_.size(); ++i) {
    const TimeWindow& w = windows_[i];
    const Sums& s = sums_[i];
    WindowMetrics& m = result[i].second;
    m.samples = s.n;
    if (!run) continue;
    const TimeSpan covered{std::max(w.begin_s, run->begin_s), std::min(w.end_s, run->end_s)};
    if (Microseconds(covered.begin_s) < Microseconds(covered.end_s)) m.covered = covered;
    if (!Covers(*run, w) || s.n == 0) continue;
    const double n = static_cast<double>(s.n);
    m.computed = true;
    m.mpa = s.abs / n;
    m.apa = std::fabs(s.sum / n);
    m.rms = std::sqrt(s.sq / n);
    m.max = s.max;
  }
  return result;
}

WindowResults NotComputed(const std::vector<TimeWindow>& windows) {
  WindowResults result;
  for (const TimeWindow& w : windows) {
    WindowMetrics m;
    m.mpa = m.apa = m.rms = m.max = kNan;
    result.emplace_back(w, m);
  }
  return result;
}

}  // namespace nhms
