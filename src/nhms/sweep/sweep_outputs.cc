#include "nhms/sweep/sweep_outputs.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "nhms/core/errors.h"
#include "nhms/core/project_files.h"
#include "nhms/sweep/python_program.h"

namespace nhms {
namespace {

std::ofstream OpenForWriting(const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot write");
  return out;
}

}  // namespace

void WriteSweepCsv(const std::string& path, const std::vector<SweepRow>& rows) {
  std::ofstream out = OpenForWriting(path);
  if (!rows.empty()) out << CsvHeader(rows.front());
  for (const SweepRow& row : rows) out << CsvLine(row);
  if (!out) throw InputError(path + ": cannot write");
}

void WriteSweepJsonl(const std::string& path, const std::vector<SweepRow>& rows) {
  std::ofstream out = OpenForWriting(path);
  for (const SweepRow& row : rows) out << ToJson(row).dump() << "\n";
  if (!out) throw InputError(path + ": cannot write");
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
  std::string out;
  char line[512];
  std::string windows;
  if (!rows.empty()) {
    for (const auto& w : rows.front().windows) {
      std::snprintf(line, sizeof line, " %12s", ("MPA " + w.first + " [m]").c_str());
      windows += line;
    }
  }
  std::snprintf(line, sizeof line, "%-36s %-11s %-8s%s %7s %s\n", "case", "controller",
                "scenario", windows.c_str(), "|u|max", "stable");
  out += line;
  for (const SweepRow& r : rows) {
    std::string figures;
    for (const auto& w : r.windows) {
      std::snprintf(line, sizeof line, " %12.3e", w.second.mpa);
      figures += line;
    }
    std::snprintf(line, sizeof line, "%-36s %-11s %-8s%s %7.2f %s\n", r.case_name.c_str(),
                  r.controller.c_str(), r.scenario.c_str(), figures.c_str(), r.u_max_abs,
                  r.stable ? "yes" : (r.fault.empty() ? "NO" : "NO (fault)"));
    out += line;
  }
  return out;
}

}  // namespace nhms
