#pragma once
// A program that nhms-run starts and owns (nhms-sim, nhms-ctrl). Started with posix_spawn in its
// own process group (a Ctrl-C at the terminal reaches nhms-run only, which stops its children in
// order), with SIGINT/SIGTERM unblocked and at their defaults, its stdout sent to our stderr (so
// `nhms-run --json` keeps stdout to itself), and $NHMS_EXIT_WITH_PARENT set so it stops when we die
// even by SIGKILL (nodes/stop_signal.h). The destructor stops it: no child outlives its owner.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace nhms {

struct ExitStatus {
  bool signaled = false;  // ended by a signal
  int code = 0;           // the exit code, or the signal's number
  bool ok() const { return !signaled && code == 0; }
  std::string Describe() const;  // "exit code 3", "signal 9"
};

class ChildProcess {
 public:
  // name: how messages call it, e.g. "nhms-ctrl (casc-lugre)". RuntimeFault if it cannot start.
  ChildProcess(std::string name, const std::string& program, const std::vector<std::string>& args);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Without waiting: has it exited? Once it has, status() tells how.
  bool Exited();
  // Waits up to `timeout` for it to exit; returns Exited().
  bool WaitFor(std::chrono::milliseconds timeout);
  // SIGTERM, up to `grace` to exit, then SIGKILL. Returns how it ended (at once if it had).
  ExitStatus Stop(std::chrono::milliseconds grace);

  const std::optional<ExitStatus>& status() const { return status_; }
  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }

 private:
  std::string name_;
  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
};

// `program` in the directory of the running executable (/proc/self/exe), as the build puts all
// nhms programs in one bin/. InputError naming both if it is not there or not executable.
std::string ProgramBesideThisOne(const std::string& program);

}  // namespace nhms
