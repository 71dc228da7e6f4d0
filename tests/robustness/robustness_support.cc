#include "robustness_support.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>

#include <gtest/gtest.h>

namespace nhms::robustness {
namespace {

std::string Quote(const std::string& arg) {
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

ProgramRun RunProgram(const std::string& program, const std::vector<std::string>& args) {
  const nhms::testing::TempDir dir;
  std::string command = Quote(std::string(NHMS_BIN_DIR) + "/" + program);
  for (const std::string& arg : args) command += " " + Quote(arg);
  command += " </dev/null >" + Quote(dir.Path("out")) + " 2>" + Quote(dir.Path("err"));
  const int status = std::system(command.c_str());
  ProgramRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = nhms::testing::ReadFile(dir.Path("out"));
  run.err = nhms::testing::ReadFile(dir.Path("err"));
  return run;
}

void ExpectOneLineError(const ProgramRun& run, const std::string& program, int code,
                        const std::vector<std::string>& fragments) {
  EXPECT_EQ(run.exit_code, code) << run.err;
  EXPECT_EQ(run.err.rfind(program + ": ", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  for (const std::string& fragment : fragments) {
    EXPECT_NE(run.err.find(fragment), std::string::npos)
        << "stderr lacks '" << fragment << "': " << run.err;
  }
}

}  // namespace nhms::robustness
