#pragma once
// PNG figures in the manner of the seed's Figs. 3-7, drawn by scripts/plot_run.py (matplotlib)
// from a trace CSV.

#include <string>

namespace nhms {

// Writes the figures into out_dir (created if missing). Throws RuntimeFault if the plotting
// script fails, InputError if it cannot be found.
void PlotFigures(const std::string& trace_csv, const std::string& out_dir);

}  // namespace nhms
