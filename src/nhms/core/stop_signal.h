#pragma once
// A request to stop, for programs that spend their time waiting in LCM: SIGINT and SIGTERM, or the
// death of the parent that started the program (nhms-run). The signals are blocked in every thread,
// so a wait in LCM's select() is never cut short with EINTR (which LCM reports as a failure), and a
// small thread takes them with sigwait() and raises a flag that the loops poll between waits.

namespace nhms {

// Call first in main(), before any other thread starts: threads inherit the blocked mask.
void InstallStopSignals();

// The environment variable a parent sets to its pid so that its child stops when it dies.
inline constexpr char kExitWithParentVariable[] = "NHMS_EXIT_WITH_PARENT";

// If $NHMS_EXIT_WITH_PARENT names our parent's pid, asks the kernel for SIGTERM when it dies
// (PR_SET_PDEATHSIG), so that a parent killed with SIGKILL leaves no orphan; if that parent is
// already gone, requests the stop at once. Call after InstallStopSignals().
void StopWithParent();

bool StopRequested();
int StopSignal();  // the signal that requested the stop, 0 if none
void RequestStop(int signal);

}  // namespace nhms
