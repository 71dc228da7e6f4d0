#include "nhms/nodes/controller_pairing.h"

namespace nhms {

void ControllerPairing::Taken(std::int64_t session, Clock::time_point now) {
  if (partner_ == 0) partner_ = session;
  last_taken_ = now;
}

void ControllerPairing::ReleaseIfSilent(Clock::time_point now) {
  if (partner_ != 0 && now - last_taken_ > takeover_after_) partner_ = 0;
}

}  // namespace nhms
