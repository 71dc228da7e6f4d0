#include "support/rig_priority.h"

#include <filesystem>
#include <string>
#include <thread>

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

namespace nhms::test {
namespace {

// Asks on a thread of its own, so that this process's threads keep their policy.
bool SchedFifoGranted(int priority) {
  bool granted = false;
  std::thread probe([&] {
    const sched_param param{priority};
    granted = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
  });
  probe.join();
  return granted;
}

bool MemoryLockGranted() {
  rlimit limit{};
  return geteuid() == 0 ||
         (getrlimit(RLIMIT_MEMLOCK, &limit) == 0 && limit.rlim_cur == RLIM_INFINITY);
}

void SetEveryThread(int policy, int priority) {
  const sched_param param{priority};
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    sched_setscheduler(std::stoi(task.path().filename().string()), policy, &param);
  }
}

}  // namespace

const std::vector<std::string>& RigPriorityArgs() {
  static const std::vector<std::string> args =
      SchedFifoGranted(kRigPriority) && MemoryLockGranted()
          ? std::vector<std::string>{"--realtime-priority", std::to_string(kRigPriority)}
          : std::vector<std::string>{};
  return args;
}

ObserverAtRigPriority::ObserverAtRigPriority() : switched_(!RigPriorityArgs().empty()) {
  if (switched_) SetEveryThread(SCHED_FIFO, kRigPriority - 1);
}

// Threads created meanwhile inherited the policy: every thread goes back.
ObserverAtRigPriority::~ObserverAtRigPriority() {
  if (switched_) SetEveryThread(SCHED_OTHER, 0);
}

std::vector<std::string> AtRigPriority(std::vector<std::string> args) {
  args.insert(args.end(), RigPriorityArgs().begin(), RigPriorityArgs().end());
  return args;
}

}  // namespace nhms::test
