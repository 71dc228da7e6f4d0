#include "nhms/core/project_files.h"

#include <filesystem>

namespace nhms {

std::string ProjectFile(const std::string& relative) {
  if (std::filesystem::exists(relative)) return relative;
  return (std::filesystem::path(NHMS_SOURCE_DIR) / relative).string();
}

}  // namespace nhms
