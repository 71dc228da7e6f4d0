#pragma once
// What nhms-sim and nhms-ctrl tell a person at a terminal about their peer (docs/interfaces.md,
// "Programs that talk"): that they wait for one, once and again every few seconds while they
// wait; that a pair is made; that it is lost. The program says who its peer is now; this turns the
// changes into lines.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace nhms {

class PeerAnnouncer {
 public:
  using Clock = std::chrono::steady_clock;

  // program: "nhms-ctrl"; peer: what it waits for, "sim"; where: "on NHMS_SENSOR (URL)". out:
  // where the lines go (flushed each), nullptr: nowhere (--quiet).
  PeerAnnouncer(std::FILE* out, std::string program, std::string peer, std::string where,
                std::chrono::milliseconds repeat = std::chrono::seconds(3));

  // The peer at `now`: its session id (session_id.h), 0 while there is none. The first call
  // starts the wait.
  void Update(std::int64_t peer_session, Clock::time_point now = Clock::now());

  // The current peer, 0: none.
  std::int64_t peer() const { return peer_; }

 private:
  void Say(const std::string& line) const;
  void StartWaiting(Clock::time_point now);

  std::FILE* out_;
  std::string program_, peer_kind_, where_;
  std::chrono::milliseconds repeat_;
  bool started_ = false;
  std::int64_t peer_ = 0;
  Clock::time_point waiting_since_{};
  Clock::time_point next_reminder_{};
};

}  // namespace nhms
