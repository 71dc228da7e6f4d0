#include "program_test_support.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "nodes/stop_signal.h"

extern char** environ;

namespace nhms::test {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string TempFile(const char* what) {
  std::string path = (std::filesystem::temp_directory_path() / "nhms-test-XXXXXX").string();
  const int fd = mkstemp(path.data());
  if (fd < 0) throw std::runtime_error(std::string("mkstemp for ") + what + " failed");
  close(fd);
  return path;
}

std::string Shell(const std::string& command) {
  std::string output;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return output;
  std::array<char, 256> line{};
  while (fgets(line.data(), static_cast<int>(line.size()), pipe.get()) != nullptr) {
    output += line.data();
  }
  return output;
}

ExitStatus FromWaitStatus(int status) {
  ExitStatus result;
  result.signaled = WIFSIGNALED(status);
  result.code = result.signaled ? WTERMSIG(status) : WEXITSTATUS(status);
  return result;
}

}  // namespace

std::string UdpmUrl(int port) {
  return "udpm://" + std::string(kMulticastGroup) + ":" + std::to_string(port) + "?ttl=0";
}

::testing::AssertionResult MulticastRoutedThroughLoopback() {
  const std::string route = Shell(std::string("ip route get ") + kMulticastGroup + " 2>&1");
  if ((" " + route).find(" dev lo ") != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "udpm tests need multicast routed through loopback; `ip route get " << kMulticastGroup
         << "` says: " << route
         << "fix: sudo ip link set lo multicast on && sudo ip route replace 224.0.0.0/4 dev lo";
}

std::string BinPath(const std::string& program) { return std::string(NHMS_BIN_DIR) + "/" + program; }

BackgroundProgram::BackgroundProgram(const std::string& program,
                                     const std::vector<std::string>& args,
                                     const std::vector<std::string>& extra_env)
    : out_path_(TempFile("stdout")), err_path_(TempFile("stderr")),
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
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path_.c_str(), O_WRONLY | O_TRUNC, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path_.c_str(), O_WRONLY | O_TRUNC, 0);
  const int error = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), envp.data());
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
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return result;
}

ProgramResult RunToEnd(const std::string& program, const std::vector<std::string>& args,
                       const std::vector<std::string>& extra_env,
                       std::chrono::milliseconds timeout) {
  BackgroundProgram running(program, args, extra_env);
  return running.Wait(timeout);
}

int CountLines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines + (!text.empty() && text.back() != '\n');
}

std::vector<pid_t> ChildrenOf(pid_t parent) {
  std::vector<pid_t> children;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    // pid (comm) state ppid ...: comm may hold spaces, so read after the last ')'.
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 1));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent && state != 'Z') children.push_back(static_cast<pid_t>(std::stoi(name)));
  }
  return children;
}

bool ProcessAlive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

}  // namespace nhms::test
