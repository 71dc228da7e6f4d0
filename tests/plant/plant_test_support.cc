#include "plant_test_support.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace nhms::testing {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string DefaultModelText() { return ReadFile(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml"); }

std::string Replace(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "model text has no '" << from << "'";
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

std::string ReplaceAll(const std::string& text, const std::string& from, const std::string& to) {
  std::string result = text;
  std::size_t count = 0;
  for (auto at = result.find(from); at != std::string::npos; at = result.find(from, at + to.size())) {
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

TempDir::TempDir() {
  std::string pattern = ::testing::TempDir() + "nhms_plant_XXXXXX";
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

std::unique_ptr<Plant> PlantFromText(const TempDir& dir, const std::string& text,
                                     const std::string& name) {
  return Plant::FromFile(dir.Write(name, text));
}

namespace {
std::string Quote(const std::string& arg) {
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}
}  // namespace

ProgramRun RunSim(const std::vector<std::string>& args) {
  const TempDir dir;
  std::string command = Quote(std::string(NHMS_BIN_DIR) + "/nhms-sim");
  for (const std::string& arg : args) command += " " + Quote(arg);
  command += " >" + Quote(dir.Path("out")) + " 2>" + Quote(dir.Path("err"));
  const int status = std::system(command.c_str());
  ProgramRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = ReadFile(dir.Path("out"));
  run.err = ReadFile(dir.Path("err"));
  return run;
}

}  // namespace nhms::testing
