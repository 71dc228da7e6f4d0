#pragma once
// One row of a sweep's output: what ran (case, its parameters' values, controller, scenario)
// and how it went (the figures of merit per window, |u|max, the saturated share, stable). No
// wall times: a sweep's rows are the same however and wherever its runs ran.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "nhms/control/figures_of_merit.h"

namespace nhms {

struct SweepRow {
  std::string case_name;
  std::vector<std::pair<std::string, double>> parameters;  // name, value used (SI)
  std::string controller;
  std::string scenario;
  std::optional<TimeSpan> span;  // the time the run covered; none: it stopped on a fault
  // label, figures (m); a window the run did not cover wholly is not computed.
  std::vector<std::pair<std::string, WindowMetrics>> windows;
  double u_max_abs = 0;  // V
  double saturated_share = 0;
  std::optional<bool> stable;  // none: too short to judge
  std::string stability;       // why not stable or not judged (RunSummary's reason); empty: stable
  std::string fault;           // why the run stopped early; empty if it ran to the end
};

// A window not computed is null, and read back as not computed; other JSON numbers that are not
// finite are written as null and read back as NaN; finite ones round-trip exactly.
nlohmann::ordered_json ToJson(const SweepRow& row);
// InputError naming `source` if the JSON is not a row.
SweepRow SweepRowFromJson(const nlohmann::ordered_json& json, const std::string& source);

// The window labels of the rows, in the order they first appear: the CSV's window columns.
std::vector<std::string> WindowLabels(const std::vector<SweepRow>& rows);

// CSV: a header from the first row's parameters and the rows' windows, numbers with 17 digits; a
// window the row does not have or did not compute gives empty fields.
std::string CsvHeader(const SweepRow& first, const std::vector<std::string>& window_labels);
std::string CsvLine(const SweepRow& row, const std::vector<std::string>& window_labels);

}  // namespace nhms
