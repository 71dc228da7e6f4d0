#pragma once
// The valve voltage of an open-loop experiment, read from CSV (docs/interfaces.md, nhms-sim
// --open-loop): a header "t,u", then one row per change, t in s, u in V. Each u holds from its t
// until the next row's; before the first row the valve gets 0 V (spool centred).

#include <istream>
#include <string>
#include <vector>

namespace nhms {

// An open-loop experiment lasts at most an hour of simulated time (its output streams to the
// file, ~70 MB at 200 Hz); a t beyond is a unit slip (ms for s) or a run that would never end.
inline constexpr double kMaxScheduleTimeS = 3600;
// The valve saturates at u_max (10 V in models/nhms.xml); a |u| beyond 1 kV is no voltage but a
// wrong unit or column, refused rather than clipped.
inline constexpr double kMaxAbsScheduleVoltage = 1000;

class VoltageSchedule {
 public:
  struct Row {
    double t = 0;  // s
    double u = 0;  // V
  };

  // Throws InputError "FILE:LINE: ..." for a missing or wrong header, a row without exactly two
  // numbers, a non-finite value, t < 0 or > kMaxScheduleTimeS, |u| > kMaxAbsScheduleVoltage, or t
  // not strictly increasing; "FILE: ..." for an unreadable file or one without rows.
  static VoltageSchedule FromFile(const std::string& path);
  static VoltageSchedule FromCsv(std::istream& in, const std::string& source);

  // Index of the row in force at time t (the last with row.t <= t), or -1 before the first.
  int RowAt(double t) const;
  double VoltageAt(double t) const;

  const std::vector<Row>& rows() const { return rows_; }
  double last_time() const { return rows_.back().t; }
  const std::string& source() const { return source_; }

 private:
  VoltageSchedule(std::vector<Row> rows, std::string source);
  std::vector<Row> rows_;  // non-empty, t strictly increasing
  std::string source_;
};

}  // namespace nhms
