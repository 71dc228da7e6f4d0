#pragma once
// What a run, or a log of one, is turned into for the user: the table of the figures of merit,
// the trace CSV and the PNG figures. nhms-run and nhms-report share it, so both look the same.

#include <string>
#include <vector>

#include "nhms/experiment/trace.h"
#include "nhms/figures/run_summary.h"

namespace nhms {

// One row per run and window: controller, inner loop, transport, window, the part of it the run
// covered, MPA, APA, RMS, max ("-" unless covered wholly), |u|max, stable. Lines end in '\n'.
std::string FormatSummaryTable(const std::vector<RunSummary>& runs);

// nhms-run --count-ops: one line per run with its operations per update; "" when none counted.
std::string FormatOpsLines(const std::vector<RunSummary>& runs);

// The trace CSV at csv_path (if not empty) and the figures in plot_dir (if not empty; the
// figures' CSV is csv_path, or plot_dir/trace.csv without one). RuntimeFault if a file cannot be
// written or plotting fails (the paths were checked up front: CheckTraceOutputs).
void WriteTraceOutputs(const std::vector<RunTrace>& traces, const std::string& csv_path,
                       const std::string& plot_dir);

}  // namespace nhms
