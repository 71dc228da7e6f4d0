#pragma once
// What nhms-identify reports (docs/identification.md, "The report"): each fitted value with its
// 95 % interval from the Jacobian, flagged where the record does not determine it; the
// correlation matrix with the badly identifiable pairs named; NRMSE per signal on the fitting
// record and on the validation record, for the start and the fitted model. As Markdown for
// people, JSON for programs, and a CSV of measured and simulated signals for the plots.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "nhms/identification/fit.h"
#include "nhms/identification/record.h"
#include "nhms/identification/replay.h"

namespace nhms {

struct Validation {
  std::string source;
  std::vector<double> nrmse_start, nrmse_fit;  // per signal
};

struct IdentificationReport {
  std::string start_model;
  std::string record;
  std::string signals = "y,p_a,p_b";  // those fitted to
  FitResult fit;
  std::optional<Validation> validation;
};

std::string FormatReportMarkdown(const IdentificationReport& report);
nlohmann::json ReportJson(const IdentificationReport& report);

// One row per sample: record ("fit" or "validation"), t, u, then measured and simulated y, p_a,
// p_b of the start and fitted models (columns y, y_start, y_fit, ...).
void WriteSignalsCsvHeader(std::ostream& out);
void WriteSignalsCsv(const std::string& which, const Record& record, const Replay& start,
                     const Replay& fitted, std::ostream& out);

}  // namespace nhms
