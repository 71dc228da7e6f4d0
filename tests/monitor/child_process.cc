#include "child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

namespace nhms::testing {
namespace {

std::string TempPath(const std::string& what) {
  static std::atomic<int> counter{0};
  return (std::filesystem::temp_directory_path() /
          ("nhms_monitor_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) +
           "." + what))
      .string();
}

}  // namespace

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv)
    : out_path_(TempPath("out")), err_path_(TempPath("err")) {
  pid_ = fork();
  if (pid_ == 0) {
    setpgid(0, 0);
    const int out = open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    const int null = open("/dev/null", O_RDONLY);
    dup2(null, STDIN_FILENO);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    std::perror(args[0]);
    _exit(127);
  }
  setpgid(pid_, pid_);
}

ChildProcess::~ChildProcess() {
  Stop();
  std::filesystem::remove(out_path_);
  std::filesystem::remove(err_path_);
}

bool ChildProcess::Running() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == 0) return true;
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  pid_ = -1;
  return false;
}

int ChildProcess::Wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (Running()) {
    if (std::chrono::steady_clock::now() >= deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return exit_code_;
}

int ChildProcess::Stop() {
  if (!Running()) return exit_code_;
  kill(-pid_, SIGTERM);
  if (Wait(std::chrono::seconds(2)) >= 0 || pid_ <= 0) return exit_code_;
  kill(-pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
  exit_code_ = -1;
  return exit_code_;
}

void ChildProcess::Signal(int signal) {
  if (Running()) kill(pid_, signal);
}

std::string ChildProcess::Stdout() const { return ReadFile(out_path_); }
std::string ChildProcess::Stderr() const { return ReadFile(err_path_); }

ProgramResult RunProgram(const std::vector<std::string>& argv, std::chrono::milliseconds timeout) {
  ChildProcess child(argv);
  ProgramResult result;
  result.exit_code = child.Wait(timeout);
  if (result.exit_code < 0) child.Stop();
  result.out = child.Stdout();
  result.err = child.Stderr();
  return result;
}

std::string IpRouteGet(const std::string& group) {
  const ProgramResult route = RunProgram({"ip", "route", "get", group}, std::chrono::seconds(5));
  return route.out + route.err;
}

}  // namespace nhms::testing
