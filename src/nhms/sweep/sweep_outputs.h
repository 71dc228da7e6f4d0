#pragma once
// What a sweep's rows are turned into: the CSV and JSON-lines files (one row per run, in run
// order), the heatmaps, and a short table on the terminal.

#include <string>
#include <vector>

#include "nhms/sweep/sweep_row.h"

namespace nhms {

// Written complete or not at all (core/output_file.h): RuntimeFault naming the file when a write
// fails (the paths were checked up front).
void WriteSweepCsv(const std::string& path, const std::vector<SweepRow>& rows);
void WriteSweepJsonl(const std::string& path, const std::vector<SweepRow>& rows);

// One PNG per pair of grid parameters into out_dir, drawn by scripts/plot_sweep.py from the
// sweep CSV at csv_path: colour the MPA of the first window any row computed (named in the
// titles), a window not computed blank, unstable runs marked. RuntimeFault if plotting fails.
void PlotSweepHeatmaps(const std::string& csv_path, const std::string& out_dir,
                       const std::vector<std::string>& grid_parameters);

// case, controller, scenario, the run's span, MPA per window ("-" where not computed), |u|max,
// stable; lines end in '\n'.
std::string FormatSweepTable(const std::vector<SweepRow>& rows);

}  // namespace nhms
