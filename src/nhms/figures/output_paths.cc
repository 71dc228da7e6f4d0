#include "nhms/figures/output_paths.h"

#include <filesystem>
#include <system_error>

#include "nhms/core/errors.h"

namespace nhms {

namespace fs = std::filesystem;

void PrepareOutputDirectory(const std::string& flag, const std::string& dir) {
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error)) {
    throw InputError(flag + " " + dir + ": exists and is not a directory");
  }
  fs::create_directories(dir, error);
  if (error) throw InputError(flag + " " + dir + ": cannot create the directory: " + error.message());
}

void RequireDistinctFiles(const std::string& input_flag, const std::string& input,
                          const std::string& output_flag, const std::string& output) {
  std::error_code error;
  // equivalent() needs both to exist; a path to a file not there yet cannot be the input.
  if (fs::equivalent(input, output, error) && !error) {
    throw InputError(output_flag + " " + output + " is the " + input_flag +
                     " file: writing it would destroy the input");
  }
}

}  // namespace nhms
