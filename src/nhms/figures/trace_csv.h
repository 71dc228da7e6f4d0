#pragma once
// Traces as CSV, one row per control sample, all runs in one long table (a `controller` column),
// SI units, full double precision. scripts/plot_run.py reads this format.

#include <string>
#include <vector>

#include "nhms/experiment/trace.h"

namespace nhms {

// Throws InputError when the file cannot be written.
void WriteTraceCsv(const std::string& path, const std::vector<RunTrace>& runs);

}  // namespace nhms
