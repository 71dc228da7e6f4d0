#pragma once
// Reads an LCM event log (the stock format that lcm-logger and lcm::LogFile write) event by event
// and refuses a file that is not a log: every byte must belong to an event, so garbage is an
// error naming the byte offset, never silently skipped. A log cut short (a logger killed, a disk
// full) is read up to its last intact event, and the caller is told how many bytes were lost.
//
// Not lcm::LogFile's reader: LCM 1.3.1's drops the last good event before bytes that are no
// event header, resynchronises past garbage, and reports on stderr instead of to its caller.

#include <cstdint>
#include <functional>
#include <string>

namespace nhms {

struct LoggedEvent {
  std::int64_t eventnum;   // as written by the logger
  std::int64_t timestamp;  // us: the logger's receive time (lcm-logger: wall clock)
  const std::string& channel;
  const std::uint8_t* data;  // valid during the callback only
  int size;                  // bytes
  std::int64_t offset;       // of the event's sync word in the file, bytes
};

struct EventLogExtent {
  std::int64_t events = 0;        // intact events read
  std::int64_t intact_bytes = 0;  // where the last intact event ends: the cut, if lost_bytes > 0
  std::int64_t lost_bytes = 0;    // after it: the start of an event cut off (0: the log is whole)
};

// Calls on_event for every intact event in order. InputError naming the file (and the byte
// offset) when it cannot be read, is empty, does not start with an LCM event, has bytes that are
// not an event, or is cut off before its first event ends.
EventLogExtent ReadEventLog(const std::string& path,
                            const std::function<void(const LoggedEvent&)>& on_event);

}  // namespace nhms
