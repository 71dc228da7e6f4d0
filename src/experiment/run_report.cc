#include "experiment/run_report.h"

#include <cstdio>
#include <filesystem>

#include "experiment/figures.h"
#include "experiment/trace_csv.h"

namespace nhms {

std::string FormatSummaryTable(const std::vector<RunSummary>& runs) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof(line), "%-11s %-6s %-6s %-6s %10s %10s %10s %10s %7s %s\n",
                "controller", "loop", "trans", "window", "MPA [m]", "APA [m]", "RMS [m]", "max [m]",
                "|u|max", "stable");
  out += line;
  for (const RunSummary& r : runs) {
    for (const auto& [window, m] : r.windows) {
      std::snprintf(line, sizeof(line), "%-11s %-6s %-6s %-6s %10.3e %10.3e %10.3e %10.3e %7.2f %s\n",
                    r.controller.c_str(), r.ideal_inner_loop ? "ideal" : "real",
                    r.transport.c_str(), window.label.c_str(), m.mpa, m.apa, m.rms, m.max,
                    r.u_max_abs, r.stable ? "yes" : "NO");
      out += line;
    }
  }
  return out;
}

void WriteTraceOutputs(const std::vector<RunTrace>& traces, const std::string& csv_path,
                       const std::string& plot_dir) {
  if (!plot_dir.empty()) std::filesystem::create_directories(plot_dir);
  if (!csv_path.empty()) WriteTraceCsv(csv_path, traces);
  if (plot_dir.empty()) return;
  std::string csv = csv_path;
  if (csv.empty()) {
    csv = (std::filesystem::path(plot_dir) / "trace.csv").string();
    WriteTraceCsv(csv, traces);
  }
  PlotFigures(csv, plot_dir);
}

}  // namespace nhms
