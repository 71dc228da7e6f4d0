#pragma once
// What stands between the command channel and the valve: every decoded command is judged against
// the sensor messages the sim has published and the commands it has taken, counted by verdict,
// and only the valid ones (on time, or late in realtime) may reach the valve. A command that is
// not finite, beyond the valve's range or answers a sensor message never sent is refused like a
// lost packet. So is one meant for another sim, or sent by a controller other than the one the
// sim is paired with (controller_pairing.h).

#include <chrono>
#include <cstdint>

#include "nhms/nodes/controller_pairing.h"
#include "nhms/transport/messages.h"

namespace nhms {

enum class CommandVerdict {
  kForOtherSim,  // answers a sensor message of another sim session
  kUnpaired,     // from a controller other than the one this sim is paired with
  kOnTime,       // answers the newest sensor message, first answer to it
  kLate,         // first answer to the sensor message before the newest
  kStale,        // a second answer to a sensor message, or one to an older message than that
  kOutOfOrder,   // seq below that of a command already taken
  kForeign,      // seq of a sensor message this sim has not published (negative or ahead)
  kNonFinite,    // u or p_l_desired NaN or infinite
  kOutOfRange,   // |u| > u_max
};

// Taken: the verdicts whose command may be held and applied.
inline bool IsTaken(CommandVerdict verdict) {
  return verdict == CommandVerdict::kOnTime || verdict == CommandVerdict::kLate;
}

struct CommandCounts {
  std::int64_t received = 0;  // judged
  std::int64_t for_other_sim = 0;
  std::int64_t unpaired = 0;
  std::int64_t on_time = 0;
  std::int64_t late = 0;
  std::int64_t stale = 0;
  std::int64_t out_of_order = 0;
  std::int64_t foreign = 0;
  std::int64_t non_finite = 0;
  std::int64_t out_of_range = 0;
};

class CommandGate {
 public:
  using Clock = ControllerPairing::Clock;

  // u_max: the valve's voltage range, V (the model's); InputError if not finite and > 0.
  // sim_session: this sim's (session_id.h). takeover_after: how long the paired controller may be
  // silent before another may pair; InputError unless > 0.
  CommandGate(double u_max, std::int64_t sim_session, Clock::duration takeover_after);

  // The sim published (or repeated) sensor message `seq`; later commands are judged against it.
  void SensorPublished(std::int64_t seq);

  // Judges and counts one decoded command received at `now`. In this order: for another sim,
  // unpaired, non-finite, out of range, foreign, out of order, stale, late, on time. The first
  // command taken pairs its controller.
  CommandVerdict Judge(const command_t& command, Clock::time_point now);

  // Before each sensor message: a partner silent past the takeover time is let go.
  void ReleaseSilentPartner(Clock::time_point now) { pairing_.ReleaseIfSilent(now); }

  void Reset();  // a new run: no sensor published, no command taken, no partner

  const CommandCounts& counts() const { return counts_; }
  std::int64_t partner() const { return pairing_.partner(); }  // controller session; 0: none

 private:
  double u_max_;
  std::int64_t sim_session_;
  ControllerPairing pairing_;
  std::int64_t newest_sensor_ = -1;  // seq of the newest sensor message published
  std::int64_t highest_taken_ = -1;  // seq of the newest command taken
  CommandCounts counts_;
};

}  // namespace nhms
