// VoltageSchedule::FromCsv (nhms-sim --open-loop IN.csv) on arbitrary bytes, as the schedule of
// one cylinder and of two: either a schedule that keeps its promises (rows, t finite, >= 0 and
// strictly increasing, one finite u per column) or one InputError line naming the file.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "nhms/core/errors.h"
#include "nhms/experiment/voltage_schedule.h"

#include "fuzz_check.h"

namespace {

void FuzzWithColumns(const std::string& text, const std::vector<std::string>& columns) {
  const std::string source = "in.csv";
  std::istringstream in(text);
  try {
    const nhms::VoltageSchedule schedule = nhms::VoltageSchedule::FromCsv(in, source, columns);
    const auto& rows = schedule.rows();
    NHMS_FUZZ_CHECK(!rows.empty(), "a schedule without rows");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& row = rows[i];
      NHMS_FUZZ_CHECK(std::isfinite(row.t) && row.t >= 0, "row t");
      NHMS_FUZZ_CHECK(row.u.size() == columns.size(), "one u per column");
      for (double u : row.u) NHMS_FUZZ_CHECK(std::isfinite(u), "row u");
      NHMS_FUZZ_CHECK(i == 0 || row.t > rows[i - 1].t, "t not increasing");
      NHMS_FUZZ_CHECK(schedule.RowAt(row.t) == static_cast<int>(i), "RowAt at a row's t");
      NHMS_FUZZ_CHECK(schedule.VoltageAt(row.t) == row.u, "VoltageAt at a row's t");
    }
    NHMS_FUZZ_CHECK(schedule.RowAt(std::nextafter(rows[0].t, -1.0)) == -1, "before the first row");
    NHMS_FUZZ_CHECK(schedule.last_time() == rows.back().t, "last_time");
  } catch (const nhms::InputError& e) {
    nhms::fuzz::CheckOneLineNaming(e.what(), source);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  FuzzWithColumns(text, {nhms::kSingleVoltageColumn});
  FuzzWithColumns(text, {"x_axis", "z_axis"});
  return 0;
}
