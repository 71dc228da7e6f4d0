#include "nhms/figures/run_report.h"

#include <cstdio>
#include <filesystem>

#include "nhms/figures/figures.h"
#include "nhms/figures/trace_csv.h"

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
      // A window without samples has no figures: "-", never zeros.
      char figures[4][16];
      const double values[4] = {m.mpa, m.apa, m.rms, m.max};
      for (int i = 0; i < 4; ++i) {
        if (m.samples > 0) {
          std::snprintf(figures[i], sizeof figures[i], "%10.3e", values[i]);
        } else {
          std::snprintf(figures[i], sizeof figures[i], "%10s", "-");
        }
      }
      std::snprintf(line, sizeof(line), "%-11s %-6s %-6s %-6s %s %s %s %s %7.2f %s\n",
                    r.controller.c_str(), r.ideal_inner_loop ? "ideal" : "real",
                    r.transport.c_str(), window.label.c_str(), figures[0], figures[1], figures[2],
                    figures[3], r.u_max_abs, r.stable ? "yes" : "NO");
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
