#pragma once
// nhms-spy's snapshot read back by the tests: the rows of its channel table.

#include <cstdint>
#include <map>
#include <sstream>
#include <string>

namespace nhms::test {

struct SpyRow {
  std::string type;
  std::int64_t count = 0, undecodable = 0;
  double rate_hz = 0, period_ms = 0, jitter_ms = 0;
};

// Rows are "[> ]CHANNEL TYPE COUNT BAD RATE PERIOD JITTER", after the header line that begins
// with "  channel" and up to the first line that does not parse.
inline std::map<std::string, SpyRow> ParseSpyTable(const std::string& out) {
  std::map<std::string, SpyRow> rows;
  std::istringstream lines(out);
  bool in_table = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  channel", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table || line.size() < 2) continue;
    std::istringstream words(line.substr(2));
    std::string channel;
    SpyRow row;
    if (!(words >> channel >> row.type >> row.count >> row.undecodable >> row.rate_hz >>
          row.period_ms >> row.jitter_ms)) {
      break;
    }
    rows[channel] = row;
  }
  return rows;
}

}  // namespace nhms::test
