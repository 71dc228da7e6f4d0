// VoltageSchedule::FromCsv (nhms-sim --open-loop IN.csv) on arbitrary bytes: either a schedule
// that keeps its promises (rows, t finite, >= 0 and strictly increasing, u finite) or one
// InputError line naming the file.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "nhms/core/errors.h"
#include "nhms/experiment/voltage_schedule.h"
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "in.csv";
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const nhms::VoltageSchedule schedule = nhms::VoltageSchedule::FromCsv(in, source);
    const auto& rows = schedule.rows();
    NHMS_FUZZ_CHECK(!rows.empty(), "a schedule without rows");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& row = rows[i];
      NHMS_FUZZ_CHECK(std::isfinite(row.t) && std::isfinite(row.u) && row.t >= 0, "row value");
      NHMS_FUZZ_CHECK(i == 0 || row.t > rows[i - 1].t, "t not increasing");
      NHMS_FUZZ_CHECK(schedule.RowAt(row.t) == static_cast<int>(i), "RowAt at a row's t");
      NHMS_FUZZ_CHECK(schedule.VoltageAt(row.t) == row.u, "VoltageAt at a row's t");
    }
    NHMS_FUZZ_CHECK(schedule.RowAt(std::nextafter(rows[0].t, -1.0)) == -1, "before the first row");
    NHMS_FUZZ_CHECK(schedule.last_time() == rows.back().t, "last_time");
  } catch (const nhms::InputError& e) {
    nhms::fuzz::CheckOneLineNaming(e.what(), source);
  }
  return 0;
}
