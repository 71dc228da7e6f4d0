#include "nhms/control/csv_scenario.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "nhms/core/decimal_number.h"
#include "nhms/core/errors.h"
#include "nhms/core/excerpt.h"
#include "nhms/core/input_file.h"
#include "nhms/core/message_text.h"

namespace nhms {

CsvScenario::CsvScenario(const std::string& path, double period_s, double limit_m) : path_(path) {
  std::istringstream in(ReadBoundedFile(path, "scenario CSV", kMaxCsvBytes));
  long line_number = 0;
  const auto fail = [&](const std::string& why) {
    throw InputError(path + ":" + std::to_string(line_number) + ": " + why);
  };
  std::string line;
  bool with_interp = false;  // header t,r,interp
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // a file written on Windows
    if (line_number == 1) {
      if (line != "t,r" && line != "t,r,interp") {
        fail("the header must be exactly 't,r' (s, m) or 't,r,interp' (interp: hold or linear)");
      }
      with_interp = line == "t,r,interp";
      continue;
    }
    std::vector<std::string> fields;
    std::istringstream split(line);
    for (std::string field; std::getline(split, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    double t = 0, r = 0;
    const std::size_t columns = with_interp ? 3 : 2;
    if (fields.size() != columns || !ParseDecimalNumber(fields[0], &t) ||
        !ParseDecimalNumber(fields[1], &r)) {
      fail(with_interp
               ? "expected 't,r,interp': two finite numbers (decimal; s, m) and hold or "
                 "linear, got '" +
                     Excerpt(line) + "'"
               : "expected 't,r', two finite numbers (decimal; s, m), got '" + Excerpt(line) + "'");
    }
    if (with_interp && fields[2] != "hold" && fields[2] != "linear") {
      fail("interp must be hold or linear, got '" + Excerpt(fields[2]) + "'");
    }
    if (!(std::abs(r) <= limit_m)) {
      fail("|r| must be <= " + FormatNumber(limit_m, 6) +
           " m, the setpoint stroke less its "
           "margin (got " +
           Excerpt(fields[1]) + ")");
    }
    if (times_.empty() && t != 0.0) fail("the first row must be at t = 0");
    if (!times_.empty() && !(t > times_.back())) fail("t must increase from row to row");
    times_.push_back(t);
    references_.push_back(r);
    linear_.push_back(with_interp && fields[2] == "linear");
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
  if (!linear_[row] || row + 1 == times_.size() || t <= times_[row]) return references_[row];
  // The straight line from row to row + 1; exact at both ends, within the rows' |r| bound.
  const double share = (t - times_[row]) / (times_[row + 1] - times_[row]);
  return references_[row] + share * (references_[row + 1] - references_[row]);
}

}  // namespace nhms
