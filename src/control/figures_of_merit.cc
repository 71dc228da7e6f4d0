#include "control/figures_of_merit.h"

#include <cmath>

namespace nhms {

std::vector<TimeWindow> PaperWindows() { return {{"0-9", 0.0, 9.0}, {"9-11", 9.0, 11.0}}; }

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
