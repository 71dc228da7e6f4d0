#pragma once
// --realtime-priority N of nhms-sim and nhms-ctrl (docs/interfaces.md, Realtime protocol): the
// process runs under SCHED_FIFO at priority N, ahead of every ordinary process, with all its memory
// locked so that no page fault stalls a period.
//
// Every thread counts: LCM's udpm provider receives on a thread of its own (started when the
// transport opens), and a message waits for that thread before the main loop can see it. With
// the main threads at SCHED_FIFO and the receive threads left at ordinary priority beside two
// busy loops, 8-37 % of the 200 Hz periods went without their command (README, Speed).
// sched_setscheduler applies to one thread, and a thread inherits the policy of the thread that
// creates it only if that was set first: so call this before opening LCM; it also sets every
// thread already there.

namespace nhms {

// Switches every thread of this process (and so every thread it creates later) to SCHED_FIFO at
// `priority` and calls mlockall(MCL_CURRENT | MCL_FUTURE).
// InputError naming --realtime-priority and the system's reason when the priority is outside
// SCHED_FIFO's range or the system refuses either step (no CAP_SYS_NICE or RLIMIT_RTPRIO, or
// RLIMIT_MEMLOCK too small): the user asked for real time and does not get it.
void EnterRealtimePriority(int priority);

}  // namespace nhms
