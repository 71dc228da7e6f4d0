#include "nhms/control/csv_scenario.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

// The whole of `text` as one finite number, or false.
bool ParseNumber(const std::string& text, double* value) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  return *end == '\0' && errno != ERANGE && std::isfinite(*value);
}

}  // namespace

CsvScenario::CsvScenario(const std::string& path, double period_s) : path_(path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open scenario file");
  long line_number = 0;
  const auto fail = [&](const std::string& why) {
    throw InputError(path + ":" + std::to_string(line_number) + ": " + why);
  };
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // a file written on Windows
    if (line_number == 1) {
      if (line != "t,r") fail("the header must be exactly 't,r' (s, m)");
      continue;
    }
    const std::size_t comma = line.find(',');
    double t = 0, r = 0;
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos ||
        !ParseNumber(line.substr(0, comma), &t) || !ParseNumber(line.substr(comma + 1), &r)) {
      fail("expected 't,r', two finite numbers (s, m), got '" + line + "'");
    }
    if (times_.empty() && t != 0.0) fail("the first row must be at t = 0");
    if (!times_.empty() && !(t > times_.back())) fail("t must increase from row to row");
    times_.push_back(t);
    references_.push_back(r);
  }
  if (line_number == 0) fail("empty file: expected the header 't,r'");
  if (times_.size() < 2) fail("needs at least two rows: the reference from t = 0, and the end");
  // The end row's own period, in microseconds as the scenario is read (ControlNode).
  if (std::round((times_.back() - times_[times_.size() - 2]) * 1e6) < std::round(period_s * 1e6)) {
    std::ostringstream why;
    why << "the last row (the end of the run) must come at least one control period (" << period_s
        << " s) after the row before";
    fail(why.str());
  }
}

double CsvScenario::RawReference(double t) const {
  // The row with the largest t_i <= t; before the first (t < 0), the first.
  const auto after = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t row = after == times_.begin() ? 0 : (after - times_.begin()) - 1;
  return references_[row];
}

}  // namespace nhms
