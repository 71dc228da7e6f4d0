#pragma once
// An excitation for identification (docs/identification.md, "The experiment"): valve voltages at
// a fixed rate, each held until the next, as nhms-sim --open-loop and nhms-run --excite take them.

#include <ostream>
#include <string>
#include <vector>

namespace nhms {

struct ExcitationSignal {
  double rate_hz = 0;     // samples per second; sample k holds over [k / rate, (k + 1) / rate)
  std::vector<double> u;  // V
};

// max |u| / rms(u); 0 for a signal that is all zero.
double CrestFactor(const std::vector<double>& u);

// Writes the schedule CSV of docs/interfaces.md (voltage_schedule.h): "t,COLUMN", one row per
// sample, t = k / rate, 17 significant digits so the file repeats the signal exactly.
void WriteExcitationCsv(const ExcitationSignal& signal, const std::string& column,
                        std::ostream& out);

}  // namespace nhms
