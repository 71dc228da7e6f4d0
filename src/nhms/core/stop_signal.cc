#include "nhms/core/stop_signal.h"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

std::atomic<int> stop_signal{0};

sigset_t StopSignalSet() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

void InstallStopSignals() {
  const sigset_t set = StopSignalSet();
  if (const int error = pthread_sigmask(SIG_BLOCK, &set, nullptr); error != 0) {
    throw RuntimeFault(std::string("blocking SIGINT/SIGTERM failed: ") + std::strerror(error));
  }
  std::thread([set] {
    for (;;) {
      int signal = 0;
      if (sigwait(&set, &signal) == 0) RequestStop(signal);
    }
  }).detach();
}

void StopWithParent() {
  const char* text = std::getenv(kExitWithParentVariable);
  if (text == nullptr || *text == '\0') return;
  char* end = nullptr;
  const long parent = std::strtol(text, &end, 10);
  if (*end != '\0' || parent <= 0) {
    throw InputError(std::string(kExitWithParentVariable) + ": '" + text + "' is not a pid");
  }
  if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0) {
    throw RuntimeFault(std::string("prctl(PR_SET_PDEATHSIG) failed: ") + std::strerror(errno));
  }
  if (getppid() != parent) RequestStop(SIGTERM);  // it died before the request took effect
}

bool StopRequested() { return stop_signal.load() != 0; }

int StopSignal() { return stop_signal.load(); }

void RequestStop(int signal) {
  int none = 0;
  stop_signal.compare_exchange_strong(none, signal);
}

}  // namespace nhms
