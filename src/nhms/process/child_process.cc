#include "nhms/process/child_process.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <thread>
#include <utility>

#include "nhms/core/errors.h"
#include "nhms/core/stop_signal.h"

extern char** environ;

namespace nhms {
namespace {

constexpr auto kPollInterval = std::chrono::milliseconds(5);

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

// Our environment, with the child told to stop when this process dies.
std::vector<std::string> ChildEnvironment() {
  const std::string key = std::string(kExitWithParentVariable) + "=";
  std::vector<std::string> environment;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    if (std::strncmp(*entry, key.c_str(), key.size()) != 0) environment.emplace_back(*entry);
  }
  environment.push_back(key + std::to_string(getpid()));
  return environment;
}

std::vector<char*> Pointers(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

// posix_spawn's attributes and file actions, released on every path.
class SpawnSetup {
 public:
  SpawnSetup() {
    posix_spawnattr_init(&attributes);
    posix_spawn_file_actions_init(&actions);
  }
  ~SpawnSetup() {
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;

  posix_spawnattr_t attributes;
  posix_spawn_file_actions_t actions;
};

}  // namespace

std::string ExitStatus::Describe() const {
  return (signaled ? "signal " : "exit code ") + std::to_string(code);
}

ChildProcess::ChildProcess(std::string name, const std::string& program,
                           const std::vector<std::string>& args)
    : name_(std::move(name)) {
  std::vector<std::string> argv_strings{program};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<std::string> env_strings = ChildEnvironment();
  std::vector<char*> argv = Pointers(argv_strings);
  std::vector<char*> envp = Pointers(env_strings);

  SpawnSetup setup;
  sigset_t none;
  sigemptyset(&none);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setflags(&setup.attributes,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&setup.attributes, 0);
  posix_spawnattr_setsigmask(&setup.attributes, &none);
  posix_spawnattr_setsigdefault(&setup.attributes, &defaults);
  posix_spawn_file_actions_adddup2(&setup.actions, STDERR_FILENO, STDOUT_FILENO);

  const int error =
      posix_spawn(&pid_, program.c_str(), &setup.actions, &setup.attributes, argv.data(), envp.data());
  if (error != 0) {
    pid_ = -1;
    throw RuntimeFault("cannot start " + name_ + " (" + program + "): " + std::strerror(error));
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_) Stop(std::chrono::milliseconds(1000));
}

bool ChildProcess::Exited() {
  if (status_) return true;
  int status = 0;
  const pid_t done = waitpid(pid_, &status, WNOHANG);
  if (done == pid_) status_ = FromWaitStatus(status);
  return status_.has_value();
}

bool ChildProcess::WaitFor(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!Exited()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(kPollInterval);
  }
  return true;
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
