#include "nhms/sweep/sweep_outputs.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "nhms/core/errors.h"
#include "nhms/core/output_file.h"
#include "nhms/core/project_files.h"
#include "nhms/sweep/python_program.h"

namespace nhms {

namespace {

// yes, NO, NO (fault), or - (too short to judge).
const char* StableText(const SweepRow& r) {
  if (!r.fault.empty()) return "NO (fault)";
  return !r.stable ? "-" : *r.stable ? "yes" : "NO";
}

}  // namespace

void WriteSweepCsv(const std::string& path, const std::vector<SweepRow>& rows) {
  OutputFile out(path);
  const std::vector<std::string> labels = WindowLabels(rows);
  if (!rows.empty()) std::fputs(CsvHeader(rows.front(), labels).c_str(), out.stream());
  for (const SweepRow& row : rows) std::fputs(CsvLine(row, labels).c_str(), out.stream());
  out.Commit();
}

void WriteSweepJsonl(const std::string& path, const std::vector<SweepRow>& rows) {
  OutputFile out(path);
  for (const SweepRow& row : rows) std::fputs((ToJson(row).dump() + "\n").c_str(), out.stream());
  out.Commit();
}

void PlotSweepHeatmaps(const std::string& csv_path, const std::string& out_dir,
                       const std::vector<std::string>& grid_parameters) {
  const std::string script = ProjectFile("scripts/plot_sweep.py");
  if (!std::filesystem::exists(script)) throw InputError(script + " not found (--plot)");
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> args = {csv_path, out_dir};
  args.insert(args.end(), grid_parameters.begin(), grid_parameters.end());
  const std::string log = (std::filesystem::path(out_dir) / "plot_sweep.log").string();
  if (RunPythonScript(script, args, log) != 0) {
    throw RuntimeFault(script + " failed on " + csv_path + ": " + LastLine(log));
  }
  std::filesystem::remove(log);
}

std::string FormatSweepTable(const std::vector<SweepRow>& rows) {
  const std::vector<std::string> labels = WindowLabels(rows);
  std::string out;
  char line[512];
  std::string windows;
  for (const std::string& label : labels) {
    std::snprintf(line, sizeof line, " %12s", ("MPA " + label + " [m]").c_str());
    windows += line;
  }
  std::snprintf(line, sizeof line, "%-36s %-11s %-8s %-11s%s %7s %s\n", "case", "controller",
                "scenario", "run [s]", windows.c_str(), "|u|max", "stable");
  out += line;
  for (const SweepRow& r : rows) {
    std::string figures;
    for (const std::string& label : labels) {
      const auto w = std::find_if(r.windows.begin(), r.windows.end(),
                                  [&](const auto& window) { return window.first == label; });
      // A window not computed (not reached, or not this row's) is "-", never zeros.
      if (w != r.windows.end() && w->second.computed) {
        std::snprintf(line, sizeof line, " %12.3e", w->second.mpa);
      } else {
        std::snprintf(line, sizeof line, " %12s", "-");
      }
      figures += line;
    }
    const std::string span = r.span ? SpanLabel(*r.span) : "-";
    std::snprintf(line, sizeof line, "%-36s %-11s %-8s %-11s%s %7.2f %s\n", r.case_name.c_str(),
                  r.controller.c_str(), r.scenario.c_str(), span.c_str(), figures.c_str(),
                  r.u_max_abs, StableText(r));
    out += line;
  }
  return out;
}

}  // namespace nhms
