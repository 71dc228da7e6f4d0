#pragma once
// A kernel filter on LCM's udpm receive socket that lets through only the packets of the channels
// a process subscribes to (issue 14). LCM 1.3.1 drops a packet without a subscriber only after its
// receive thread has woken for it; on one group every process hears every message, so each
// process woke for ~4 messages a period and used ~1-2. With the filter the kernel drops the others
// before they are queued: no wake-up. What reaches LCM's own checks is unchanged, so a process
// handles exactly the messages it did before, and every other listener on the group (lcm-logger,
// nhms-spy, a log) still receives all of them: the filter is per socket.
//
// Classic BPF on a UDP socket sees the UDP header (8 bytes) and the payload. A short LCM message
// ("LC02" magic, seqno, channel, NUL, data) is passed when its channel is one of the list; every
// other packet (fragments of a large message, foreign traffic) is passed for LCM to judge.

#include <string>
#include <vector>

namespace nhms {

// Replaces the filter of socket `fd` with one passing only `channels` (exact names); with
// `pass_all` removes the filter. Returns false if the kernel refuses (the socket then keeps its
// previous filter; callers fall back to pass_all).
bool SetChannelFilter(int fd, const std::vector<std::string>& channels, bool pass_all);

}  // namespace nhms
