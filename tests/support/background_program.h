#pragma once
// The real programs as the tests run them: argv without a shell (found on PATH unless it holds a
// '/'), stdin from /dev/null, stdout and stderr captured in temporary files, and told to stop if
// the test dies.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

#include "nhms/process/child_process.h"

namespace nhms::test {

// NHMS_BIN_DIR/program, where the build puts the nhms programs.
std::string BinPath(const std::string& program);

struct ProgramResult {
  ExitStatus status;
  std::string out;  // stdout
  std::string err;  // stderr
  double wall_s = 0;
  // The exit code, or -1 if a signal ended it.
  int exit_code() const { return status.signaled ? -1 : status.code; }
};

// A program running in the background. Its environment is ours plus `extra_env`
// ("NAME=value"). The destructor kills it if it still runs.
class BackgroundProgram {
 public:
  BackgroundProgram(const std::string& program, const std::vector<std::string>& args,
                    const std::vector<std::string>& extra_env = {});
  ~BackgroundProgram();
  BackgroundProgram(const BackgroundProgram&) = delete;
  BackgroundProgram& operator=(const BackgroundProgram&) = delete;

  bool Exited();
  // Waits for the end (SIGKILL after `timeout`, noted in err) and returns what it did.
  ProgramResult Wait(std::chrono::milliseconds timeout = std::chrono::seconds(60));
  void Signal(int signal);
  // What it has written to stderr so far.
  std::string Stderr() const;
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  std::string out_path_, err_path_;
  std::optional<ExitStatus> status_;
  std::chrono::steady_clock::time_point start_;
};

// Runs `program` to its end (killed after `timeout`) and returns what it did.
ProgramResult RunToEnd(const std::string& program, const std::vector<std::string>& args,
                       const std::vector<std::string>& extra_env = {},
                       std::chrono::milliseconds timeout = std::chrono::seconds(60));

}  // namespace nhms::test
