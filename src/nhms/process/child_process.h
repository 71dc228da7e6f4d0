#pragma once
// A program that nhms-run starts and owns (nhms-sim, nhms-ctrl, an outside controller). Started in
// its own process group (a Ctrl-C at the terminal reaches nhms-run only, which stops its children
// in order), with SIGINT/SIGTERM unblocked and at their defaults, its stdout sent to our stderr (so
// `nhms-run --json` keeps stdout to itself) or both captured, and sent SIGTERM when we die, even by
// SIGKILL (PR_SET_PDEATHSIG, set before its exec; $NHMS_EXIT_WITH_PARENT tells the nhms programs
// the same, nodes/stop_signal.h). The destructor stops it: no child outlives its owner.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace nhms {

struct ExitStatus {
  bool signaled = false;  // ended by a signal
  int code = 0;           // the exit code, or the signal's number
  bool ok() const { return !signaled && code == 0; }
  std::string Describe() const;  // "exit code 3", "signal 9"
};

// Where a child's stdout and stderr go: to our stderr, or into a pipe that ReadOutputToEnd reads
// (for a short task whose one-line answer the owner relays in its own words).
enum class ChildOutput { kOurStderr, kCaptured };

class ChildProcess {
 public:
  // name: how messages call it, e.g. "nhms-ctrl (casc-lugre)". program: a path, or a name looked up
  // on PATH. environment: NAME=VALUE entries added to ours (replacing ours of the same name).
  // RuntimeFault naming it and why if it cannot start (not found, not executable, exec failed).
  // inherited_fd >= 0: a descriptor of ours the child gets as its descriptor `inherited_as` (e.g.
  // the read end of a pipe with a secret, transport/key_options.h); no other is passed on by this
  // call.
  ChildProcess(std::string name, const std::string& program, const std::vector<std::string>& args,
               const std::vector<std::string>& environment = {},
               ChildOutput output = ChildOutput::kOurStderr, int inherited_fd = -1,
               int inherited_as = -1);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Without waiting: has it exited? Once it has, status() tells how.
  bool Exited();
  // Waits up to `timeout` for it to exit, asleep until it does (no polling); returns Exited().
  bool WaitFor(std::chrono::milliseconds timeout);
  // Sleeps until one of `children` has exited or `timeout` has passed; true if one has.
  static bool WaitForAny(const std::vector<ChildProcess*>& children,
                         std::chrono::milliseconds timeout);
  // SIGTERM, up to `grace` to exit, then SIGKILL. Returns how it ended (at once if it had).
  ExitStatus Stop(std::chrono::milliseconds grace);
  // ChildOutput::kCaptured: all it writes, read until it closes its end, then waits for its exit
  // (status() says how it ended).
  std::string ReadOutputToEnd();
  // ChildOutput::kCaptured: what it has written since the last read, without waiting.
  std::string ReadAvailableOutput();

  const std::optional<ExitStatus>& status() const { return status_; }
  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }

 private:
  std::string name_;
  pid_t pid_ = -1;
  int exit_fd_ = -1;    // pidfd: readable once the child has exited
  int output_fd_ = -1;  // ChildOutput::kCaptured: the read end of its stdout and stderr
  std::optional<ExitStatus> status_;
};

// The file a program named without a '/' is, looked up on PATH as a shell would (PATH unset:
// /usr/bin:/bin; an empty entry: the working directory); "" if it is not there. A name with a '/'
// is itself.
std::string ResolveProgram(const std::string& program);

// `program` in the directory of the running executable (/proc/self/exe), as the build puts all
// nhms programs in one bin/. InputError naming both if it is not there or not executable.
std::string ProgramBesideThisOne(const std::string& program);

}  // namespace nhms
