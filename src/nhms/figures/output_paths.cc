#include "nhms/figures/output_paths.h"

#include <filesystem>
#include <system_error>

#include "nhms/core/errors.h"
#include "nhms/process/child_process.h"

namespace nhms {

namespace fs = std::filesystem;

void PrepareOutputDirectory(const std::string& flag, const std::string& dir) {
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error)) {
    throw InputError(flag + " " + dir + ": exists and is not a directory");
  }
  fs::create_directories(dir, error);
  if (error)
    throw InputError(flag + " " + dir + ": cannot create the directory: " + error.message());
}

std::vector<NamedPath> CheckTraceOutputs(const std::string& csv_path, const std::string& plot_dir,
                                         const std::vector<NamedPath>& inputs,
                                         std::vector<NamedPath> other_outputs) {
  if (!plot_dir.empty()) PrepareOutputDirectory("--plot", plot_dir);
  std::vector<NamedPath> outputs;
  if (!csv_path.empty()) {
    outputs.push_back({"--csv", csv_path});
  } else if (!plot_dir.empty()) {
    outputs.push_back({"--plot", (fs::path(plot_dir) / "trace.csv").string()});
  }
  for (const NamedPath& output : outputs) {
    CheckOutputPath(output, inputs, other_outputs);
    other_outputs.push_back(output);
  }
  return other_outputs;
}

std::vector<NamedPath> CommandFileInputs(const std::string& flag,
                                         const std::vector<std::string>& command) {
  std::vector<NamedPath> inputs;
  for (const std::string& word : command) {
    std::error_code error;
    if (fs::is_regular_file(word, error)) inputs.push_back({flag, word});
  }
  // The program as ChildProcess will start it.
  if (command.empty() || command.front().find('/') != std::string::npos) return inputs;
  const std::string program = ResolveProgram(command.front());
  if (!program.empty()) inputs.push_back({flag, program});
  return inputs;
}

}  // namespace nhms
