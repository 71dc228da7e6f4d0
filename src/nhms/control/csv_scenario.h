#pragma once
// A scenario from a file (docs/control.md "Scenarios"). The header is `t,r` (s, m) or
// `t,r,interp`; then one row per point of the raw reference. With `t,r` each row's r holds from
// its t until the next row's. With `t,r,interp` each row says how the reference goes on to the
// next row: `hold` (r held, as with `t,r`) or `linear` (a straight line to the next row's r), so
// ramps, sines and chirps need no staircase of rows. The run ends at the last row's t (its r is
// reached by a `linear` row before it, else never used; its own interp is not used), which must
// come at least one control period after the row before. The first row is at t = 0, so the
// reference is defined from the start; t strictly increases and every number is a finite decimal
// one, |r| at most the setpoint rule's limit (the config's stroke less its margin, as
// NHMS_SETPOINT's targets). The file is read up to kMaxCsvBytes (core/input_file.h). Anything
// else is refused with InputError "FILE:LINE: why".

#include <string>
#include <vector>

#include "nhms/control/scenario.h"

namespace nhms {

class CsvScenario : public Scenario {
 public:
  CsvScenario(const std::string& path, double period_s, double limit_m);

  const std::string& name() const override { return path_; }
  double RawReference(double t) const override;
  double duration() const override { return times_.back(); }

 private:
  std::string path_;
  std::vector<double> times_;       // s, strictly increasing from 0
  std::vector<double> references_;  // m, at times_[i]
  std::vector<bool> linear_;        // from row i to row i + 1: a straight line; else r_i held
};

}  // namespace nhms
