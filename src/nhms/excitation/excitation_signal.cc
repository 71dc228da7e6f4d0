#include "nhms/excitation/excitation_signal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nhms {

double CrestFactor(const std::vector<double>& u) {
  double peak = 0, sum_sq = 0;
  for (double x : u) {
    peak = std::max(peak, std::abs(x));
    sum_sq += x * x;
  }
  if (sum_sq == 0) return 0;
  return peak / std::sqrt(sum_sq / static_cast<double>(u.size()));
}

void WriteExcitationCsv(const ExcitationSignal& signal, const std::string& column,
                        std::ostream& out) {
  out << "t," << column << "\n";
  char row[80];
  for (std::size_t k = 0; k < signal.u.size(); ++k) {
    std::snprintf(row, sizeof row, "%.17g,%.17g\n", static_cast<double>(k) / signal.rate_hz,
                  signal.u[k]);
    out << row;
  }
}

}  // namespace nhms
