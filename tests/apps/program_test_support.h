#pragma once
// For the tests that run the real nhms programs (from NHMS_BIN_DIR) over udpm: the loopback route
// check every udpm test makes first, per-test URLs, and programs run in the background with their
// output captured.

#include <gtest/gtest.h>
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "experiment/child_process.h"

namespace nhms::test {

inline constexpr char kMulticastGroup[] = "239.255.76.67";

// udpm on the test's own port (76NN), ttl=0.
std::string UdpmUrl(int port);

// Passes when `ip route get 239.255.76.67` goes via dev lo; otherwise says what it goes via and
// how to fix it. Every udpm test asserts it before anything else.
::testing::AssertionResult MulticastRoutedThroughLoopback();

std::string BinPath(const std::string& program);

struct ProgramResult {
  ExitStatus status;
  std::string out;  // stdout
  std::string err;  // stderr
  double wall_s = 0;
};

// A program running in the background, stdout and stderr captured in temporary files. Its
// environment is ours plus `extra_env` ("NAME=value"); it is told to stop if the test dies. The
// destructor kills it if it still runs.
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
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  std::string out_path_, err_path_;
  std::optional<ExitStatus> status_;
  std::chrono::steady_clock::time_point start_;
};

ProgramResult RunToEnd(const std::string& program, const std::vector<std::string>& args,
                       const std::vector<std::string>& extra_env = {},
                       std::chrono::milliseconds timeout = std::chrono::seconds(60));

// The lines of a text, the last one without its newline counted too.
int CountLines(const std::string& text);

// The processes whose parent is `parent` (from /proc), and whether one still exists (a zombie
// counts as gone).
std::vector<pid_t> ChildrenOf(pid_t parent);
bool ProcessAlive(pid_t pid);

}  // namespace nhms::test
