#include "nhms/nodes/peer_announcer.h"

#include <utility>

#include "nhms/core/message_text.h"
#include "nhms/transport/session_id.h"

namespace nhms {

PeerAnnouncer::PeerAnnouncer(std::FILE* out, std::string program, std::string peer,
                             std::string where, std::chrono::milliseconds repeat)
    : out_(out),
      program_(std::move(program)),
      peer_kind_(std::move(peer)),
      where_(std::move(where)),
      repeat_(repeat) {}

void PeerAnnouncer::Update(std::int64_t peer_session, Clock::time_point now) {
  if (!started_) {
    started_ = true;
    if (peer_session == 0) StartWaiting(now);
  }
  if (peer_session != peer_) {
    if (peer_ != 0) Say("lost the " + peer_kind_ + " (" + DescribeSession(peer_) + ")");
    if (peer_session != 0) {
      Say("paired with the " + peer_kind_ + " (" + DescribeSession(peer_session) + ")");
    } else {
      StartWaiting(now);
    }
    peer_ = peer_session;
    return;
  }
  if (peer_ == 0 && now >= next_reminder_) {
    // The reminder's due time, a whole multiple of the repeat: what a loaded machine delays is
    // the line, not the wait it reports.
    const double waited_s = std::chrono::duration<double>(next_reminder_ - waiting_since_).count();
    Say("still waiting for a " + peer_kind_ + " " + where_ + " (" + FormatNumber(waited_s, 2) +
        " s)");
    next_reminder_ += repeat_;
  }
}

void PeerAnnouncer::StartWaiting(Clock::time_point now) {
  Say("waiting for a " + peer_kind_ + " " + where_);
  waiting_since_ = now;
  next_reminder_ = now + repeat_;
}

void PeerAnnouncer::Say(const std::string& line) const {
  if (out_ == nullptr) return;
  std::fprintf(out_, "%s: %s\n", program_.c_str(), line.c_str());
  std::fflush(out_);
}

}  // namespace nhms
