#include "nhms/experiment/voltage_schedule.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(Trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

double ParseNumber(const std::string& field, const std::string& where, const char* column) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  if (field.empty() || *end != '\0' || errno == ERANGE) {
    throw InputError(where + ": " + column + " '" + field + "' is not a number");
  }
  if (!std::isfinite(value)) {
    throw InputError(where + ": " + column + " must be finite (got '" + field + "')");
  }
  return value;
}

std::string Bound(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

VoltageSchedule VoltageSchedule::FromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the voltage schedule");
  return FromCsv(in, path);
}

VoltageSchedule VoltageSchedule::FromCsv(std::istream& in, const std::string& source) {
  std::string line;
  int number = 0;
  bool header = false;
  std::vector<Row> rows;
  std::string previous_t;  // as written, for messages
  while (std::getline(in, line)) {
    ++number;
    const std::string where = source + ":" + std::to_string(number);
    if (Trim(line).empty()) continue;
    const std::vector<std::string> fields = SplitFields(line);
    if (!header) {
      if (fields != std::vector<std::string>{"t", "u"}) {
        throw InputError(where + ": the header must be 't,u' (got '" + Trim(line) + "')");
      }
      header = true;
      continue;
    }
    if (fields.size() != 2) {
      throw InputError(where + ": expected 2 fields 't,u' (got " + std::to_string(fields.size()) +
                       ")");
    }
    const Row row{ParseNumber(fields[0], where, "t"), ParseNumber(fields[1], where, "u")};
    if (row.t < 0) throw InputError(where + ": t must be >= 0 (got " + fields[0] + ")");
    if (row.t > kMaxScheduleTimeS) {
      throw InputError(where + ": t must be <= " + Bound(kMaxScheduleTimeS) + " s (got " +
                       fields[0] + ")");
    }
    if (std::abs(row.u) > kMaxAbsScheduleVoltage) {
      throw InputError(where + ": |u| must be <= " + Bound(kMaxAbsScheduleVoltage) + " V (got " +
                       fields[1] + ")");
    }
    if (!rows.empty() && !(row.t > rows.back().t)) {
      throw InputError(where + ": t must increase strictly (got " + fields[0] + " after " +
                       previous_t + ")");
    }
    rows.push_back(row);
    previous_t = fields[0];
  }
  if (!header) throw InputError(source + ": empty file, expected the header 't,u'");
  if (rows.empty()) throw InputError(source + ": no rows after the header 't,u'");
  return VoltageSchedule(std::move(rows), source);
}

VoltageSchedule::VoltageSchedule(std::vector<Row> rows, std::string source)
    : rows_(std::move(rows)), source_(std::move(source)) {}

int VoltageSchedule::RowAt(double t) const {
  const auto after = std::upper_bound(rows_.begin(), rows_.end(), t,
                                      [](double time, const Row& row) { return time < row.t; });
  return static_cast<int>(after - rows_.begin()) - 1;
}

double VoltageSchedule::VoltageAt(double t) const {
  const int row = RowAt(t);
  return row < 0 ? 0.0 : rows_[row].u;
}

}  // namespace nhms
