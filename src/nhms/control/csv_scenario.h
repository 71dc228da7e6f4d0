#pragma once
// A scenario from a file (docs/control.md "Scenarios"): the header `t,r` (s, m), then one row per
// change of the raw reference, held from the row's t until the next row's. The run ends at the
// last row's t (its r is never followed), which must come at least one control period after the
// row before. The first row is at t = 0, so the reference is defined from the start; t strictly
// increases and every number is finite. Anything else is refused with InputError "FILE:LINE: why".

#include <string>
#include <vector>

#include "nhms/control/scenario.h"

namespace nhms {

class CsvScenario : public Scenario {
 public:
  CsvScenario(const std::string& path, double period_s);

  const std::string& name() const override { return path_; }
  double RawReference(double t) const override;
  double duration() const override { return times_.back(); }

 private:
  std::string path_;
  std::vector<double> times_;       // s, strictly increasing from 0
  std::vector<double> references_;  // m, held from times_[i]
};

}  // namespace nhms
