#include "support/read_file.h"

#include <fstream>
#include <sstream>

namespace nhms::test {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace nhms::test
