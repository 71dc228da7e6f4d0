#pragma once

#include <string>

namespace nhms::test {

// A fresh directory for one test's files, removed with everything in it when the test ends.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  // Writes `contents` to `name` in the directory, returns the path.
  std::string Write(const std::string& name, const std::string& contents) const;
  std::string Path(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace nhms::test
