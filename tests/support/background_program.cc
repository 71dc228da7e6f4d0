#include "support/background_program.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "nhms/core/stop_signal.h"

#include "support/read_file.h"

extern char** environ;

namespace nhms::test {
namespace {

std::string TempFile(const char* what) {
  std::string path = (std::filesystem::temp_directory_path() / "nhms-test-XXXXXX").string();
  const int fd = mkstemp(path.data());
  if (fd < 0) throw std::runtime_error(std::string("mkstemp for ") + what + " failed");
  close(fd);
  return path;
}

ExitStatus FromWaitStatus(int status) {
  ExitStatus result;
  result.signaled = WIFSIGNALED(status);
  result.code = result.signaled ? WTERMSIG(status) : WEXITSTATUS(status);
  return result;
}

}  // namespace

std::string BinPath(const std::string& program) {
  return std::string(NHMS_BIN_DIR) + "/" + program;
}

BackgroundProgram::BackgroundProgram(const std::string& program,
                                     const std::vector<std::string>& args,
                                     const std::vector<std::string>& extra_env)
    : out_path_(TempFile("stdout")),
      err_path_(TempFile("stderr")),
      start_(std::chrono::steady_clock::now()) {
  std::vector<std::string> argv_strings{program};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) env_strings.emplace_back(*e);
  env_strings.insert(env_strings.end(), extra_env.begin(), extra_env.end());
  env_strings.push_back(std::string(kExitWithParentVariable) + "=" + std::to_string(getpid()));
  std::vector<char*> argv, envp;
  for (std::string& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  for (std::string& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path_.c_str(), O_WRONLY | O_TRUNC,
                                   0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path_.c_str(), O_WRONLY | O_TRUNC,
                                   0);
  // An ordinary process, whatever this test's own priority (ObserverAtRigPriority): its own
  // flags decide whether it runs in real time.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  const sched_param ordinary{};
  posix_spawnattr_setschedpolicy(&attributes, SCHED_OTHER);
  posix_spawnattr_setschedparam(&attributes, &ordinary);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSCHEDULER);
  const int error =
      posix_spawnp(&pid_, program.c_str(), &actions, &attributes, argv.data(), envp.data());
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw std::runtime_error("cannot start " + program + ": " + std::strerror(error));
  }
}

BackgroundProgram::~BackgroundProgram() {
  if (!Exited()) {
    kill(pid_, SIGKILL);
    Wait(std::chrono::seconds(5));
  }
  std::filesystem::remove(out_path_);
  std::filesystem::remove(err_path_);
}

bool BackgroundProgram::Exited() {
  if (status_) return true;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) status_ = FromWaitStatus(status);
  return status_.has_value();
}

void BackgroundProgram::Signal(int signal) {
  if (!Exited()) kill(pid_, signal);
}

std::string BackgroundProgram::Stderr() const { return ReadFile(err_path_); }

ProgramResult BackgroundProgram::Wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool timed_out = false;
  while (!Exited()) {
    if (std::chrono::steady_clock::now() > deadline && !timed_out) {
      kill(pid_, SIGKILL);
      timed_out = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ProgramResult result;
  result.status = *status_;
  result.out = ReadFile(out_path_);
  result.err = ReadFile(err_path_);
  if (timed_out) result.err += "[test: killed after the timeout]\n";
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return result;
}

ProgramResult RunToEnd(const std::string& program, const std::vector<std::string>& args,
                       const std::vector<std::string>& extra_env,
                       std::chrono::milliseconds timeout) {
  BackgroundProgram running(program, args, extra_env);
  return running.Wait(timeout);
}

}  // namespace nhms::test
