#include "nhms/experiment/voltage_schedule.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "nhms/core/decimal_number.h"
#include "nhms/core/errors.h"
#include "nhms/core/excerpt.h"
#include "nhms/core/input_file.h"
#include "nhms/core/message_text.h"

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
  double value = 0;
  if (ParseDecimalNumber(field, &value)) return value;
  char* end = nullptr;
  if (!field.empty() && !std::isfinite(std::strtod(field.c_str(), &end)) && *end == '\0') {
    throw InputError(where + ": " + column + " must be finite (got '" + Excerpt(field) + "')");
  }
  throw InputError(where + ": " + column + " '" + Excerpt(field) +
                   "' is not a number (finite, decimal)");
}

std::string Bound(double value) { return FormatNumber(value, 6); }

// Which column each voltage field of the header holds: t first, then every column once, in any
// order. Empty if the header is not that.
std::vector<std::size_t> HeaderSlots(const std::vector<std::string>& fields,
                                     const std::vector<std::string>& columns) {
  if (fields.size() != columns.size() + 1 || fields[0] != "t") return {};
  std::vector<std::size_t> slot;
  for (std::size_t i = 1; i < fields.size(); ++i) {
    const auto found = std::find(columns.begin(), columns.end(), fields[i]);
    if (found == columns.end()) return {};
    const auto column = static_cast<std::size_t>(found - columns.begin());
    if (std::find(slot.begin(), slot.end(), column) != slot.end()) return {};
    slot.push_back(column);
  }
  return slot;
}

}  // namespace

VoltageSchedule VoltageSchedule::FromFile(const std::string& path,
                                          const std::vector<std::string>& columns) {
  std::istringstream in(ReadBoundedFile(path, "voltage schedule CSV", kMaxCsvBytes));
  return FromCsv(in, path, columns);
}

VoltageSchedule VoltageSchedule::FromCsv(std::istream& in, const std::string& source,
                                         const std::vector<std::string>& columns) {
  std::string expected = "t";  // the header as the messages show it
  for (const std::string& column : columns) expected += "," + column;
  const std::size_t width = columns.size() + 1;
  std::string line;
  int number = 0;
  bool header = false;
  std::vector<std::size_t> slot;  // slot[field - 1]: the column that field holds
  std::vector<Row> rows;
  std::string previous_t;  // as written, for messages
  while (std::getline(in, line)) {
    ++number;
    const std::string where = source + ":" + std::to_string(number);
    if (Trim(line).empty()) continue;
    const std::vector<std::string> fields = SplitFields(line);
    if (!header) {
      slot = HeaderSlots(fields, columns);
      if (slot.empty()) {
        throw InputError(
            where + ": the header must be '" + expected + "'" +
            (columns.size() > 1 ? " (one voltage column per cylinder, any order)" : "") +
            " (got '" + Excerpt(Trim(line)) + "')");
      }
      header = true;
      continue;
    }
    if (fields.size() != width) {
      throw InputError(where + ": expected " + std::to_string(width) + " fields '" + expected +
                       "' (got " + std::to_string(fields.size()) + ")");
    }
    Row row{ParseNumber(fields[0], where, "t"), std::vector<double>(columns.size())};
    for (std::size_t i = 1; i < width; ++i) {
      row.u[slot[i - 1]] = ParseNumber(fields[i], where, columns[slot[i - 1]].c_str());
    }
    if (row.t < 0) throw InputError(where + ": t must be >= 0 (got " + fields[0] + ")");
    if (row.t > kMaxScheduleTimeS) {
      throw InputError(where + ": t must be <= " + Bound(kMaxScheduleTimeS) + " s (got " +
                       fields[0] + ")");
    }
    for (std::size_t i = 1; i < width; ++i) {
      if (std::abs(row.u[slot[i - 1]]) > kMaxAbsScheduleVoltage) {
        throw InputError(where + ": |" + columns[slot[i - 1]] + "| must be <= " +
                         Bound(kMaxAbsScheduleVoltage) + " V (got " + fields[i] + ")");
      }
    }
    if (!rows.empty() && !(row.t > rows.back().t)) {
      throw InputError(where + ": t must increase strictly (got " + fields[0] + " after " +
                       previous_t + ")");
    }
    rows.push_back(std::move(row));
    previous_t = fields[0];
  }
  if (!header) throw InputError(source + ": empty file, expected the header '" + expected + "'");
  if (rows.empty()) throw InputError(source + ": no rows after the header '" + expected + "'");
  return VoltageSchedule(std::move(rows), source);
}

VoltageSchedule::VoltageSchedule(std::vector<Row> rows, std::string source)
    : rows_(std::move(rows)),
      before_first_(rows_.front().u.size(), 0.0),
      source_(std::move(source)) {}

int VoltageSchedule::RowAt(double t) const {
  const auto after = std::upper_bound(rows_.begin(), rows_.end(), t,
                                      [](double time, const Row& row) { return time < row.t; });
  return static_cast<int>(after - rows_.begin()) - 1;
}

const std::vector<double>& VoltageSchedule::VoltageAt(double t) const {
  const int row = RowAt(t);
  return row < 0 ? before_first_ : rows_[row].u;
}

}  // namespace nhms
