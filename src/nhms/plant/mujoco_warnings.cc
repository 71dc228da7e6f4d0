#include "nhms/plant/mujoco_warnings.h"

#include <mutex>
#include <utility>

#include <mujoco/mujoco.h>

namespace nhms {
namespace {

thread_local std::string captured;

void Capture(const char* message) {
  if (!captured.empty()) captured += "; ";
  captured += message;
}

}  // namespace

void CaptureMujocoWarnings() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mju_user_warning == nullptr) mju_user_warning = &Capture;
  });
}

std::string TakeMujocoWarning() { return std::exchange(captured, std::string()); }

}  // namespace nhms
