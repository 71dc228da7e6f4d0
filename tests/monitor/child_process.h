#pragma once
// The real programs as child processes for the monitor tests: argv without a shell, stdout and
// stderr captured in files, each child in its own process group so it and its children stop
// together, and stopped by its own pid when the test is done.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace nhms::testing {

struct ProgramResult {
  int exit_code = -1;  // -1: killed by a signal or timed out
  std::string out;
  std::string err;
};

class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();  // Stop()
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool Running();
  // Waits up to `timeout` for the exit; the exit code, or -1 if it did not exit normally in time.
  int Wait(std::chrono::milliseconds timeout);
  void Signal(int signal);  // to the child alone, e.g. SIGINT as Ctrl-C sends it
  // SIGTERM to the child's group, SIGKILL after 2 s; returns the exit code as Wait does.
  int Stop();
  std::string Stdout() const;
  std::string Stderr() const;

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
  std::string out_path_, err_path_;
};

// Runs to the end (killed after `timeout`) and returns what it printed.
ProgramResult RunProgram(const std::vector<std::string>& argv,
                         std::chrono::milliseconds timeout = std::chrono::seconds(60));

// `ip route get GROUP` as the shell says it, for the loopback check of every udpm test.
std::string IpRouteGet(const std::string& group);

std::string ReadFile(const std::string& path);

}  // namespace nhms::testing
