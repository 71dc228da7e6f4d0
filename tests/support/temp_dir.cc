#include "support/temp_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace nhms::test {

TempDir::TempDir() {
  std::string pattern = ::testing::TempDir() + "nhms_test_XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) ADD_FAILURE() << "mkdtemp failed";
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::Write(const std::string& name, const std::string& contents) const {
  const std::string path = Path(name);
  std::ofstream(path) << contents;
  return path;
}

}  // namespace nhms::test
