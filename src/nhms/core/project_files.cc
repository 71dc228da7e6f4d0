#include "nhms/core/project_files.h"

#include <filesystem>
#include <system_error>

namespace nhms {

std::string ProjectFile(const std::string& relative) {
  namespace fs = std::filesystem;
  if (fs::exists(relative)) return relative;
  // An installed program, <prefix>/bin/<program>, has its files in <prefix>/share/nhms.
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = program.parent_path().parent_path() / NHMS_INSTALL_DATADIR / relative;
    if (fs::exists(installed, error)) return installed.string();
  }
  return (fs::path(NHMS_SOURCE_DIR) / relative).string();
}

}  // namespace nhms
