#include "nhms/core/project_files.h"

#include <filesystem>
#include <system_error>

namespace nhms {
namespace {

std::string& ProjectFilesDirectory() {
  static std::string directory;  // empty: none named
  return directory;
}

}  // namespace

void UseProjectFilesFrom(const std::string& directory) { ProjectFilesDirectory() = directory; }

std::string ProjectFile(const std::string& relative) {
  namespace fs = std::filesystem;
  if (fs::exists(relative)) return relative;
  std::error_code error;
  if (!ProjectFilesDirectory().empty()) {
    const fs::path own = fs::path(ProjectFilesDirectory()) / relative;
    if (fs::exists(own, error)) return own.string();
  }
  // An installed program, <prefix>/bin/<program>, has its files in <prefix>/share/nhms.
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed =
        program.parent_path().parent_path() / NHMS_INSTALL_DATADIR / relative;
    if (fs::exists(installed, error)) return installed.string();
  }
  return (fs::path(NHMS_SOURCE_DIR) / relative).string();
}

}  // namespace nhms
