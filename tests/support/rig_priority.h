#pragma once
// The realtime rig as the tests run it: as a rig is meant to run (README, Speed), nhms-sim and
// nhms-ctrl under SCHED_FIFO wherever the machine grants it. An ordinary rig's periods wait
// behind whatever else the machine runs: on a busy CI machine 14 % of them went without their
// command (5 % is the tests' bound); beside two busy loops on the project's VM a SCHED_FIFO rig
// misses a few in 10^4.

#include <string>
#include <vector>

namespace nhms::test {

// The SCHED_FIFO priority of a test's rig: that of the README's realtime benchmark.
inline constexpr int kRigPriority = 50;

// {"--realtime-priority", "50"} where this user may run threads under SCHED_FIFO at that
// priority and lock their memory (as root), else {}: the same rig as an ordinary process.
const std::vector<std::string>& RigPriorityArgs();

// `args` followed by RigPriorityArgs().
std::vector<std::string> AtRigPriority(std::vector<std::string> args);

// While it lives, every thread of this process (the receive threads of its LCM instances too)
// runs under SCHED_FIFO one below the rig, where granted: the test watching a rig timestamps the
// rig's messages as LCM receives them, and a test waiting behind ordinary load stamped a
// controller's last command 1.6 ms late beside three busy loops. Programs started meanwhile still
// start as ordinary processes (BackgroundProgram).
class ObserverAtRigPriority {
 public:
  ObserverAtRigPriority();
  ~ObserverAtRigPriority();
  ObserverAtRigPriority(const ObserverAtRigPriority&) = delete;
  ObserverAtRigPriority& operator=(const ObserverAtRigPriority&) = delete;

 private:
  bool switched_;
};

}  // namespace nhms::test
