#pragma once
// Session ids (docs/interfaces.md, isolation): each sim and controller draws one at start and
// carries it in its messages, so that the two ends of a loop can pair up and tell a second
// publisher on their channels from their partner. The id holds the process id in its upper 32 bits,
// to name the other party in a message, and 32 random bits below, so that a restarted process with
// a reused pid is still a new party.

#include <cstdint>
#include <string>

namespace nhms {

// A new id for this process: (pid << 32) | 32 random bits, never 0 (0 means "none" in messages).
std::int64_t NewSessionId();

// The process id an id holds: whose session it is (nhms-run tells its own sim's messages apart).
std::int64_t ProcessOfSession(std::int64_t session);

// "pid 1234, session 000004d2a1b2c3d4": the process behind an id, for one-line messages.
std::string DescribeSession(std::int64_t session);

}  // namespace nhms
