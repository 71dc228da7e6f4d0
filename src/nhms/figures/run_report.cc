#include "nhms/figures/run_report.h"

#include <cstdio>
#include <filesystem>

#include "nhms/control/figures_of_merit.h"
#include "nhms/figures/figures.h"
#include "nhms/figures/trace_csv.h"

namespace nhms {
namespace {

// yes, NO, or - (too short to judge).
const char* StableText(const std::optional<bool>& stable) {
  return !stable ? "-" : *stable ? "yes" : "NO";
}

}  // namespace

std::string FormatSummaryTable(const std::vector<RunSummary>& runs) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof(line), "%-11s %-6s %-6s %-9s %-11s %10s %10s %10s %10s %7s %s\n",
                "controller", "loop", "trans", "window", "covered [s]", "MPA [m]", "APA [m]",
                "RMS [m]", "max [m]", "|u|max", "stable");
  out += line;
  bool apa_near_zero = false;
  for (const RunSummary& r : runs) {
    for (const auto& [window, m] : r.windows) {
      // A window the run did not cover wholly has no figures: "-", never zeros.
      char figures[4][16];
      const double values[4] = {m.mpa, m.apa, m.rms, m.max};
      for (int i = 0; i < 4; ++i) {
        if (m.computed) {
          std::snprintf(figures[i], sizeof figures[i], "%10.3e", values[i]);
        } else {
          std::snprintf(figures[i], sizeof figures[i], "%10s", "-");
        }
      }
      if (m.computed && !ApaIsMeaningful(m)) {
        std::snprintf(figures[1], sizeof figures[1], "%10s", "~0");
        apa_near_zero = true;
      }
      const std::string covered = m.covered ? SpanLabel(*m.covered) : "none";
      std::snprintf(line, sizeof(line), "%-11s %-6s %-6s %-9s %-11s %s %s %s %s %7.2f %s\n",
                    r.controller.c_str(), r.ideal_inner_loop ? "ideal" : "real",
                    r.transport.c_str(), window.label.c_str(), covered.c_str(), figures[0],
                    figures[1], figures[2], figures[3], r.u_max_abs, StableText(r.stable));
      out += line;
    }
  }
  if (apa_near_zero) {
    out +=
        "APA ~0: the mean error is below a tenth of its RMS, no bias to speak of (its value is in "
        "--json)\n";
  }
  return out;
}

std::string FormatOpsLines(const std::vector<RunSummary>& runs) {
  std::string out;
  char line[256];
  for (const RunSummary& r : runs) {
    if (!r.ops_per_update) continue;
    std::snprintf(line, sizeof(line),
                  "%-11s ops per update: %.1f mul/div, %.1f add/sub, %.1f functions\n",
                  r.controller.c_str(), r.ops_per_update->mul_div, r.ops_per_update->add_sub,
                  r.ops_per_update->functions);
    out += line;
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
