#pragma once
// One row of a sweep's output: what ran (case, its parameters' values, controller, scenario)
// and how it went (the figures of merit per window, |u|max, the saturated share, stable). No
// wall times: a sweep's rows are the same however and wherever its runs ran.

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "nhms/control/figures_of_merit.h"

namespace nhms {

struct SweepRow {
  std::string case_name;
  std::vector<std::pair<std::string, double>> parameters;  // name, value used (SI)
  std::string controller;
  std::string scenario;
  std::vector<std::pair<std::string, WindowMetrics>> windows;  // label, figures (m)
  double u_max_abs = 0;        // V
  double saturated_share = 0;
  bool stable = false;
  std::string fault;           // why the run stopped early; empty if it ran to the end
};

// JSON numbers that are not finite (a diverged run's figures) are written as null and read
// back as NaN; finite ones round-trip exactly.
nlohmann::ordered_json ToJson(const SweepRow& row);
// InputError naming `source` if the JSON is not a row.
SweepRow SweepRowFromJson(const nlohmann::ordered_json& json, const std::string& source);

// CSV: a header from the first row's parameters and windows, numbers with 17 digits.
std::string CsvHeader(const SweepRow& first);
std::string CsvLine(const SweepRow& row);

}  // namespace nhms
