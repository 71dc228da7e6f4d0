#pragma once
// --realtime-priority N of nhms-sim and nhms-ctrl (docs/interfaces.md, Realtime protocol): the process runs
// under SCHED_FIFO at priority N, ahead of every ordinary process, with all its memory locked so
// that no page fault stalls a period.

namespace nhms {

// Switches this process to SCHED_FIFO at `priority` and calls mlockall(MCL_CURRENT | MCL_FUTURE).
// InputError naming --realtime-priority and the system's reason when the priority is outside
// SCHED_FIFO's range or the system refuses either step (no CAP_SYS_NICE or RLIMIT_RTPRIO, or
// RLIMIT_MEMLOCK too small): the user asked for real time and does not get it.
void EnterRealtimePriority(int priority);

}  // namespace nhms
