#include "nhms/analysis/step_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nhms {
namespace {

// The first time the response reaches `level`, interpolated between samples; NaN if never.
double FirstCrossing(const std::vector<double>& response, double level, double period_s) {
  for (std::size_t k = 1; k < response.size(); ++k) {
    if (response[k] >= level) {
      const double before = response[k - 1];
      return period_s * (static_cast<double>(k - 1) + (level - before) / (response[k] - before));
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

StepFigures StepFiguresOf(const std::vector<double>& response, double step, double period_s) {
  std::vector<double> normalised;
  for (double r : response) normalised.push_back(r / step);
  StepFigures f;
  f.rise_time_s =
      FirstCrossing(normalised, 0.9, period_s) - FirstCrossing(normalised, 0.1, period_s);
  f.overshoot = std::max(0.0, *std::max_element(normalised.begin(), normalised.end()) - 1);
  return f;
}

}  // namespace nhms
