#include "nhms/nodes/realtime_priority.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <sched.h>
#include <sys/mman.h>
#include <sys/types.h>

#include "nhms/core/errors.h"

namespace nhms {

void EnterRealtimePriority(int priority) {
  const std::string flag = "--realtime-priority " + std::to_string(priority);
  const int lowest = sched_get_priority_min(SCHED_FIFO);
  const int highest = sched_get_priority_max(SCHED_FIFO);
  if (priority < lowest || priority > highest) {
    throw InputError(flag + ": SCHED_FIFO priorities are " + std::to_string(lowest) + " to " +
                     std::to_string(highest));
  }
  // Memory first: locked pages before the priority, so the locking itself runs unprivileged.
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    throw InputError(flag + ": mlockall refused: " + std::strerror(errno) +
                     " (raise RLIMIT_MEMLOCK, e.g. ulimit -l unlimited, or run with "
                     "CAP_IPC_LOCK)");
  }
  sched_param param{};
  param.sched_priority = priority;
  // This thread first (0), so that any thread it creates meanwhile inherits the policy.
  std::vector<pid_t> threads = {0};
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    threads.push_back(static_cast<pid_t>(std::stol(task.path().filename().string())));
  }
  for (const pid_t tid : threads) {
    if (sched_setscheduler(tid, SCHED_FIFO, &param) != 0) {
      throw InputError(flag + ": SCHED_FIFO refused: " + std::strerror(errno) +
                       " (needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at least " +
                       std::to_string(priority) + ")");
    }
  }
}

}  // namespace nhms
