#pragma once
// Traces as CSV, one row per control sample, all runs in one long table (a `controller` column),
// SI units, full double precision. scripts/plot_run.py reads this format.

#include <string>
#include <vector>

#include "nhms/experiment/trace.h"

namespace nhms {

// Written complete or not at all (core/output_file.h): RuntimeFault naming the file when a
// write fails.
void WriteTraceCsv(const std::string& path, const std::vector<RunTrace>& runs);

}  // namespace nhms
