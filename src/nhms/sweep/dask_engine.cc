#include "nhms/sweep/dask_engine.h"

#include <filesystem>
#include <fstream>

#include <stdlib.h>

#include "nhms/core/errors.h"
#include "nhms/core/project_files.h"
#include "nhms/sweep/python_program.h"

namespace nhms {
namespace {

// A fresh directory for the run and row files, removed with them when done.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "nhms-sweep-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw RuntimeFault("cannot make a temporary directory like " + pattern);
    }
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::string DriverScript() {
  std::string script = ProjectFile("scripts/sweep_dask.py");
  if (!std::filesystem::exists(script)) throw InputError(script + " not found (--engine dask)");
  return script;
}

}  // namespace

std::vector<SweepRow> RunOnDask(const std::vector<SweepRun>& runs, const DaskOptions& options) {
  const std::string script = DriverScript();
  const ScratchDir scratch;
  const std::string runs_path = scratch.File("runs.jsonl");
  const std::string rows_path = scratch.File("rows.jsonl");
  const std::string log_path = scratch.File("driver.log");
  {
    std::ofstream out(runs_path);
    for (const SweepRun& run : runs) out << ToJson(run).dump() << "\n";
    if (!out) throw RuntimeFault("cannot write " + runs_path);
  }
  std::vector<std::string> args = {"--binary",  options.sweep_binary,
                                   "--runs",    runs_path,
                                   "--rows",    rows_path,
                                   "--workers", std::to_string(options.local_workers)};
  if (!options.scheduler.empty()) {
    args.push_back("--scheduler");
    args.push_back(options.scheduler);
  }
  if (RunPythonScript(script, args, log_path) != 0) {
    throw RuntimeFault("dask engine: " + LastLine(log_path));
  }
  std::ifstream in(rows_path);
  std::vector<SweepRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    try {
      rows.push_back(SweepRowFromJson(nlohmann::ordered_json::parse(line), rows_path));
    } catch (const nlohmann::json::exception& e) {
      throw RuntimeFault("dask engine: " + rows_path + ": " + e.what());
    }
  }
  if (rows.size() != runs.size()) {
    throw RuntimeFault("dask engine: " + std::to_string(rows.size()) + " rows for " +
                       std::to_string(runs.size()) + " runs in " + rows_path);
  }
  return rows;
}

}  // namespace nhms
