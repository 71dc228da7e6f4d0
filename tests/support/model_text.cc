#include "support/model_text.h"

#include <gtest/gtest.h>

#include <regex>

#include "support/read_file.h"

namespace nhms::test {

std::string DefaultModelText() {
  return ReadFile(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml");
}

std::string Replace(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "model text has no '" << from << "'";
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

std::string ReplaceAll(const std::string& text, const std::string& from, const std::string& to) {
  std::string result = text;
  std::size_t count = 0;
  for (auto at = result.find(from); at != std::string::npos;
       at = result.find(from, at + to.size())) {
    result.replace(at, from.size(), to);
    ++count;
  }
  EXPECT_GT(count, 0u) << "model text has no '" << from << "'";
  return result;
}

std::string WithNumeric(const std::string& text, const std::string& name, const std::string& data) {
  const std::regex numeric("<numeric name=\"" + name + "\" data=\"[^\"]*\"/>");
  EXPECT_TRUE(std::regex_search(text, numeric)) << "model text has no numeric '" << name << "'";
  return std::regex_replace(text, numeric, "<numeric name=\"" + name + "\" data=\"" + data + "\"/>",
                            std::regex_constants::format_first_only);
}

}  // namespace nhms::test
