#pragma once
// Which controller a sim obeys (docs/interfaces.md, isolation). The first controller whose command
// the sim takes becomes its partner; from then on commands of any other controller session are
// refused, until the partner has been silent (no command taken) for longer than the takeover
// time: then the pairing is released, the sensor messages say so (controller_session 0), and the
// next controller to answer pairs, as a restarted one does after a crash.

#include <chrono>
#include <cstdint>

namespace nhms {

class ControllerPairing {
 public:
  using Clock = std::chrono::steady_clock;

  // takeover_after: the partner's silence after which another controller may pair (> 0).
  explicit ControllerPairing(Clock::duration takeover_after) : takeover_after_(takeover_after) {}

  // A command of `session` may be judged on its merits: there is no partner, or it is the partner.
  bool Admits(std::int64_t session) const { return partner_ == 0 || partner_ == session; }
  // A command of `session` was taken at `now`: pairs it if there is no partner.
  void Taken(std::int64_t session, Clock::time_point now);
  // Releases the partner if it has been silent past the takeover time at `now`.
  void ReleaseIfSilent(Clock::time_point now);
  void Reset() { partner_ = 0; }

  std::int64_t partner() const { return partner_; }  // 0: none

 private:
  Clock::duration takeover_after_;
  std::int64_t partner_ = 0;
  Clock::time_point last_taken_;
};

}  // namespace nhms
