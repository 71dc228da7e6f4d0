#include "nhms/identification/record.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "nhms/core/errors.h"
#include "nhms/core/input_file.h"
#include "nhms/monitor/log_traces.h"
#include "nhms/transport/channel_names.h"

namespace nhms {
namespace {

constexpr std::size_t kMinSamples = 10;

bool IsLcmLog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[4] = {};
  in.read(reinterpret_cast<char*>(magic), 4);
  // LCM's event sync word 0xEDA1DA01, big-endian.
  return in && magic[0] == 0xED && magic[1] == 0xA1 && magic[2] == 0xDA && magic[3] == 0x01;
}

void CheckSpacing(Record& r) {
  if (r.size() < kMinSamples) {
    throw InputError(r.source + ": " + std::to_string(r.size()) +
                     " samples; a fit needs at least " + std::to_string(kMinSamples));
  }
  r.period_s = r.t[1] - r.t[0];
  for (std::size_t k = 1; k < r.size(); ++k) {
    const double dt = r.t[k] - r.t[k - 1];
    if (!(std::abs(dt - r.period_s) <= 1e-6 * r.period_s + 1e-12)) {
      throw InputError(r.source + ": samples not evenly spaced at t = " + std::to_string(r.t[k]) +
                       " s (" + std::to_string(dt) + " s after the one before, not " +
                       std::to_string(r.period_s) + "): a fit replays them at one period");
    }
  }
}

Record FromTrace(const RunTrace& trace, const std::string& source) {
  Record r;
  r.source = source;
  for (const TraceSample& s : trace.samples) {
    r.t.push_back(s.sensor.t);
    r.u.push_back(s.controller.u);
    r.y.push_back(s.sensor.y);
    r.p_a.push_back(s.sensor.p_a);
    r.p_b.push_back(s.sensor.p_b);
  }
  return r;
}

Record FromCsv(const std::string& path) {
  std::istringstream in(ReadBoundedFile(path, "record CSV", kMaxCsvBytes));
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty; want a header t,u,y,p_a,p_b");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> header;
  {
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) header.push_back(cell);
  }
  const char* wanted[] = {"t", "u", "y", "p_a", "p_b"};
  int column[5];
  for (int w = 0; w < 5; ++w) {
    column[w] = -1;
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == wanted[w]) column[w] = static_cast<int>(c);
    }
    if (column[w] < 0) {
      throw InputError(path + ":1: no column '" + wanted[w] +
                       "' (want t,u,y,p_a,p_b: s, V, m, Pa, Pa)");
    }
  }
  Record r;
  r.source = path;
  std::vector<double>* out[] = {&r.t, &r.u, &r.y, &r.p_a, &r.p_b};
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    if (cells.size() != header.size()) {
      throw InputError(path + ":" + std::to_string(line_number) + ": " +
                       std::to_string(cells.size()) + " cells, the header has " +
                       std::to_string(header.size()));
    }
    for (int w = 0; w < 5; ++w) {
      const std::string& text = cells[column[w]];
      char* end = nullptr;
      const double x = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !std::isfinite(x)) {
        throw InputError(path + ":" + std::to_string(line_number) + ": " + wanted[w] + " '" + text +
                         "' is not a finite number");
      }
      out[w]->push_back(x);
    }
  }
  return r;
}

}  // namespace

Record RecordFromTrace(const RunTrace& trace, const std::string& source) {
  Record r = FromTrace(trace, source);
  CheckSpacing(r);
  return r;
}

Record ReadRecord(const std::string& path) {
  // A regular file within the log's bound before either reader opens it (/dev/zero, a folder).
  RequireBoundedRegularFile(path, "record", kMaxEventLogBytes);
  Record r =
      IsLcmLog(path)
          ? FromTrace(ReadLogTraces(path, ChannelNames(kDefaultChannelPrefix)).traces.front(), path)
          : FromCsv(path);
  CheckSpacing(r);
  return r;
}

Record Window(const Record& record, double from_s, double to_s) {
  Record w;
  w.source = record.source;
  w.period_s = record.period_s;
  for (std::size_t k = 0; k < record.size(); ++k) {
    if (record.t[k] < from_s - 1e-9 || record.t[k] >= to_s - 1e-9) continue;
    w.t.push_back(record.t[k]);
    w.u.push_back(record.u[k]);
    w.y.push_back(record.y[k]);
    w.p_a.push_back(record.p_a[k]);
    w.p_b.push_back(record.p_b[k]);
  }
  if (w.size() < kMinSamples) {
    throw InputError(record.source + ": fewer than " + std::to_string(kMinSamples) +
                     " samples in " + std::to_string(from_s) + " .. " + std::to_string(to_s) +
                     " s");
  }
  return w;
}

}  // namespace nhms
