#include "support/lcm_fields.h"

#include <algorithm>
#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include "support/read_file.h"

namespace nhms::test {
namespace {

const std::filesystem::path kLcmTypes = std::filesystem::path(NHMS_SOURCE_DIR) / "lcm_types";

}  // namespace

std::vector<LcmField> LcmFields(const std::string& type) {
  const std::filesystem::path path = kLcmTypes / (type + ".lcm");
  const std::string text = ReadFile(path.string());
  EXPECT_FALSE(text.empty()) << "cannot read " << path;
  const std::string source = std::regex_replace(text, std::regex("//[^\n]*"), "");
  const std::size_t open = source.find('{', source.find("struct " + type));
  const std::size_t close = open == std::string::npos ? open : source.find('}', open);
  if (close == std::string::npos) {
    ADD_FAILURE() << path << ": no struct " << type << " { ... }";
    return {};
  }
  const std::string body = source.substr(open + 1, close - open - 1);
  // TYPE NAME; or TYPE NAME[LENGTH];
  const std::regex field(R"(\b[A-Za-z_]\w*\s+([A-Za-z_]\w*)\s*(?:\[\s*(\d+)\s*\])?\s*;)");
  std::vector<LcmField> fields;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), field);
       it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    if (m[1] == "mac") continue;
    fields.push_back({m[1], m[2].matched ? std::stoi(m[2]) : 0});
  }
  EXPECT_FALSE(fields.empty()) << path << ": no fields";
  return fields;
}

std::vector<std::string> LcmTypes() {
  std::vector<std::string> types;
  for (const auto& entry : std::filesystem::directory_iterator(kLcmTypes)) {
    if (entry.path().extension() == ".lcm") types.push_back(entry.path().stem().string());
  }
  std::sort(types.begin(), types.end());
  return types;
}

}  // namespace nhms::test
