#pragma once
// The valve voltages of an open-loop experiment, read from CSV (docs/interfaces.md, nhms-sim
// --open-loop): a header "t,u" (one cylinder) or "t,N1,N2,..." (one column per cylinder, in any
// order), then one row per change, t in s, the voltages in V. Each row holds from its t until the
// next row's; before the first row every valve gets 0 V (spool centred).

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
// The voltage column of a single-cylinder schedule.
inline constexpr char kSingleVoltageColumn[] = "u";

class VoltageSchedule {
 public:
  struct Row {
    double t = 0;           // s
    std::vector<double> u;  // V, one per column of `columns`, in its order
  };

  // `columns` names the voltage columns the header must have besides t: {"u"} for one cylinder
  // (kSingleVoltageColumn), else the cylinders' names. Throws InputError "FILE:LINE: ..." for a
  // missing or wrong header, a row without exactly one number per column, a non-finite value,
  // t < 0 or > kMaxScheduleTimeS, a |u| > kMaxAbsScheduleVoltage, or t not strictly increasing;
  // "FILE: ..." for an unreadable file or one without rows.
  static VoltageSchedule FromFile(const std::string& path, const std::vector<std::string>& columns);
  static VoltageSchedule FromCsv(std::istream& in, const std::string& source,
                                 const std::vector<std::string>& columns);

  // Index of the row in force at time t (the last with row.t <= t), or -1 before the first.
  int RowAt(double t) const;
  const std::vector<double>& VoltageAt(double t) const;

  const std::vector<Row>& rows() const { return rows_; }
  double last_time() const { return rows_.back().t; }
  const std::string& source() const { return source_; }

 private:
  VoltageSchedule(std::vector<Row> rows, std::string source);
  std::vector<Row> rows_;             // non-empty, t strictly increasing
  std::vector<double> before_first_;  // 0 V for every column
  std::string source_;
};

}  // namespace nhms
