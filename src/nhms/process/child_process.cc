#include "nhms/process/child_process.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <utility>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include "nhms/core/errors.h"
#include "nhms/core/stop_signal.h"

namespace nhms {
namespace {

ExitStatus FromWaitStatus(int status) {
  ExitStatus result;
  if (WIFSIGNALED(status)) {
    result.signaled = true;
    result.code = WTERMSIG(status);
  } else {
    result.code = WEXITSTATUS(status);
  }
  return result;
}

// Our environment with `extra` (NAME=VALUE, replacing ours of the same name), and the child told to
// stop when this process dies.
std::vector<std::string> ChildEnvironment(const std::vector<std::string>& extra) {
  std::vector<std::string> environment = extra;
  environment.push_back(std::string(kExitWithParentVariable) + "=" + std::to_string(getpid()));
  const auto overridden = [&](const char* entry) {
    for (const std::string& e : environment) {
      const std::size_t name = e.find('=') + 1;
      if (std::strncmp(entry, e.c_str(), name) == 0) return true;
    }
    return false;
  };
  for (char** entry = environ; *entry != nullptr; ++entry) {
    if (!overridden(*entry)) environment.emplace_back(*entry);
  }
  return environment;
}

std::vector<char*> Pointers(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

// Every descriptor from 3 up closed at exec: the child gets stdin, stdout and stderr (and the one
// it is handed), not the parent's LCM sockets (opened by LCM without close-on-exec) nor another
// child's pipes.
void CloseOnExecFrom3() {
  if (close_range(3, ~0U, CLOSE_RANGE_CLOEXEC) == 0) return;
  const long open_max = sysconf(_SC_OPEN_MAX);  // a kernel before 5.11: one by one
  for (int fd = 3; fd < (open_max > 0 ? open_max : 1024); ++fd) fcntl(fd, F_SETFD, FD_CLOEXEC);
}

// In the child between fork and exec (async-signal-safe calls only): its own process group,
// SIGINT/SIGTERM/SIGPIPE at their defaults and unblocked, stdout to our stderr (or both to
// `output`, when >= 0), no other descriptor but `inherited_fd` (as `inherited_as`), SIGTERM when
// the parent dies (even by SIGKILL); exec's errno, if it fails, down `report` (itself closed at
// exec) and exit 127.
[[noreturn]] void ExecChild(const char* program, char* const* argv, char* const* envp, pid_t parent,
                            int report, int output, int inherited_fd, int inherited_as) {
  setpgid(0, 0);
  for (const int signal_number : {SIGINT, SIGTERM, SIGPIPE}) signal(signal_number, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  if (output >= 0) dup2(output, STDERR_FILENO);
  dup2(STDERR_FILENO, STDOUT_FILENO);
  CloseOnExecFrom3();
  // After the output's: it may have had the number. dup2 leaves the copy open across exec.
  if (inherited_fd >= 0 && inherited_fd != inherited_as) dup2(inherited_fd, inherited_as);
  if (inherited_fd >= 0 && inherited_fd == inherited_as) fcntl(inherited_as, F_SETFD, 0);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(127);  // it died before the request took effect
  execve(program, argv, envp);
  const int error = errno;
  [[maybe_unused]] const ssize_t written = write(report, &error, sizeof error);
  _exit(127);
}

}  // namespace

std::string ResolveProgram(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::string dir = dirs.substr(begin, end - begin);
    std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return "";
}

std::string ExitStatus::Describe() const {
  return (signaled ? "signal " : "exit code ") + std::to_string(code);
}

ChildProcess::ChildProcess(std::string name, const std::string& program,
                           const std::vector<std::string>& args,
                           const std::vector<std::string>& environment, ChildOutput output,
                           int inherited_fd, int inherited_as)
    : name_(std::move(name)) {
  const std::string path = ResolveProgram(program);
  if (path.empty())
    throw RuntimeFault("cannot start " + name_ + ": " + program + " is not on PATH");
  std::vector<std::string> argv_strings{program};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<std::string> env_strings = ChildEnvironment(environment);
  std::vector<char*> argv = Pointers(argv_strings);
  std::vector<char*> envp = Pointers(env_strings);

  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) {
    throw RuntimeFault("cannot start " + name_ + ": pipe: " + std::strerror(errno));
  }
  int captured[2] = {-1, -1};
  if (output == ChildOutput::kCaptured && pipe2(captured, O_CLOEXEC) != 0) {
    const int pipe_error = errno;
    close(report[0]);
    close(report[1]);
    throw RuntimeFault("cannot start " + name_ + ": pipe: " + std::strerror(pipe_error));
  }
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ == 0) {
    ExecChild(path.c_str(), argv.data(), envp.data(), parent, report[1], captured[1], inherited_fd,
              inherited_as);
  }
  const int fork_error = errno;
  close(report[1]);
  if (captured[1] >= 0) close(captured[1]);
  output_fd_ = captured[0];
  int exec_error = 0;
  ssize_t got = 0;
  if (pid_ > 0) {
    while ((got = read(report[0], &exec_error, sizeof exec_error)) < 0 && errno == EINTR) {
    }
  }
  close(report[0]);
  if (pid_ < 0) {
    if (output_fd_ >= 0) close(output_fd_);
    throw RuntimeFault("cannot start " + name_ + " (" + program +
                       "): fork: " + std::strerror(fork_error));
  }
  if (got == sizeof exec_error) {  // exec failed: the child has exited 127
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    if (output_fd_ >= 0) close(output_fd_);
    throw RuntimeFault("cannot start " + name_ + " (" + path + "): " + std::strerror(exec_error));
  }
  exit_fd_ = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));
  if (exit_fd_ < 0) {
    const int open_error = errno;
    Stop(std::chrono::milliseconds(0));
    if (output_fd_ >= 0) close(output_fd_);
    throw RuntimeFault("cannot watch " + name_ + " (pidfd_open): " + std::strerror(open_error));
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_) Stop(std::chrono::milliseconds(1000));
  if (exit_fd_ >= 0) close(exit_fd_);
  if (output_fd_ >= 0) close(output_fd_);
}

namespace {

// Reads the captured output into `text` while `more` says there may be some, up to its end (the
// child closed its side) or an error.
template <typename More>
void ReadOutput(int fd, std::string* text, const More& more) {
  char buffer[4096];
  while (fd >= 0 && more()) {
    const ssize_t got = read(fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    text->append(buffer, static_cast<std::size_t>(got));
  }
}

}  // namespace

std::string ChildProcess::ReadAvailableOutput() {
  std::string text;
  pollfd ready{output_fd_, POLLIN, 0};
  ReadOutput(output_fd_, &text,
             [&] { return poll(&ready, 1, 0) > 0 && (ready.revents & POLLIN) != 0; });
  return text;
}

std::string ChildProcess::ReadOutputToEnd() {
  std::string text;
  ReadOutput(output_fd_, &text, [] { return true; });
  while (!WaitFor(std::chrono::milliseconds(1000))) {
  }
  return text;
}

bool ChildProcess::Exited() {
  if (status_) return true;
  int status = 0;
  const pid_t done = waitpid(pid_, &status, WNOHANG);
  if (done == pid_) status_ = FromWaitStatus(status);
  return status_.has_value();
}

bool ChildProcess::WaitFor(std::chrono::milliseconds timeout) {
  return WaitForAny({this}, timeout) && Exited();
}

bool ChildProcess::WaitForAny(const std::vector<ChildProcess*>& children,
                              std::chrono::milliseconds timeout) {
  std::vector<pollfd> fds;
  for (ChildProcess* child : children) {
    if (child->Exited()) return true;
    fds.push_back({child->exit_fd_, POLLIN, 0});
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    const int wait_ms = static_cast<int>(std::max<std::chrono::milliseconds::rep>(left.count(), 0));
    const int ready = poll(fds.data(), fds.size(), wait_ms);
    if (ready > 0) break;
    if (ready == 0) return false;
    if (errno != EINTR) {
      throw RuntimeFault(std::string("waiting for a child process failed: ") +
                         std::strerror(errno));
    }
  }
  bool any = false;
  for (ChildProcess* child : children) any = child->Exited() || any;
  return any;
}

ExitStatus ChildProcess::Stop(std::chrono::milliseconds grace) {
  if (Exited()) return *status_;
  kill(pid_, SIGTERM);
  if (!WaitFor(grace)) {
    kill(pid_, SIGKILL);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    status_ = FromWaitStatus(status);
  }
  return *status_;
}

std::string ProgramBesideThisOne(const std::string& program) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw RuntimeFault("cannot read /proc/self/exe: " + error.message());
  const std::filesystem::path path = self.parent_path() / program;
  if (access(path.c_str(), X_OK) != 0) {
    throw InputError(program + " not found beside " + self.string() + " (looked for " +
                     path.string() + "; build the " + program + " target)");
  }
  return path.string();
}

}  // namespace nhms
