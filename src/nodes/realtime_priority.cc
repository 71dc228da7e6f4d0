#include "nodes/realtime_priority.h"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/errors.h"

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
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
    throw InputError(flag + ": SCHED_FIFO refused: " + std::strerror(errno) +
                     " (needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at least " +
                     std::to_string(priority) + ")");
  }
}

}  // namespace nhms
