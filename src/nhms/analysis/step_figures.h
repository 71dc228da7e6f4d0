#pragma once
// Rise time and overshoot of a sampled step response, for comparing the linear pressure loop
// with a simulation of it.

#include <vector>

namespace nhms {

struct StepFigures {
  double rise_time_s = 0;  // 10 % to 90 % of the step, linearly interpolated between samples
  double overshoot = 0;    // (max - step) / step, 0 if it never passes the step
};

// response[k] at t = k period_s, for a step of `step` from 0 at k = 0; rise_time_s is NaN if
// the response never reaches 90 %.
StepFigures StepFiguresOf(const std::vector<double>& response, double step, double period_s);

}  // namespace nhms
