#include "support/model_text.h"

#include <regex>

#include <gtest/gtest.h>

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

namespace {

// The text between `open` and `close` (both excluded); fails the test if either is absent.
std::string Between(const std::string& text, const std::string& open, const std::string& close) {
  const auto start = text.find(open);
  const auto end = text.find(close, start);
  EXPECT_TRUE(start != std::string::npos && end != std::string::npos)
      << "model text has no " << open << "..." << close;
  if (start == std::string::npos || end == std::string::npos) return "";
  return text.substr(start + open.size(), end - start - open.size());
}

// Every name="..." and joint="..." of `section` prefixed with cylinder `cylinder`'s.
std::string Prefixed(const std::string& section, const std::string& cylinder) {
  std::string result = ReplaceAll(section, "name=\"", "name=\"" + cylinder + "/");
  if (result.find("joint=\"") == std::string::npos) return result;
  return ReplaceAll(result, "joint=\"", "joint=\"" + cylinder + "/");
}

}  // namespace

std::string TwoCylinderModelText() {
  std::string text = DefaultModelText();
  for (const char* tag : {"custom", "worldbody", "actuator"}) {
    const std::string open = std::string("<") + tag + ">", close = std::string("</") + tag + ">";
    const std::string section = Between(text, open, close);
    text = Replace(text, open + section + close,
                   open + Prefixed(section, "a") + Prefixed(section, "b") + close);
  }
  return text;
}

std::string WithNumeric(const std::string& text, const std::string& name, const std::string& data) {
  const std::regex numeric("<numeric name=\"" + name + "\" data=\"[^\"]*\"/>");
  EXPECT_TRUE(std::regex_search(text, numeric)) << "model text has no numeric '" << name << "'";
  return std::regex_replace(text, numeric, "<numeric name=\"" + name + "\" data=\"" + data + "\"/>",
                            std::regex_constants::format_first_only);
}

}  // namespace nhms::test
