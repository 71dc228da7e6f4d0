#pragma once
// Reads an LCM event log (the stock format that lcm-logger and lcm::LogFile write) event by event
// and refuses a file that is not one whole log: every byte must belong to an event, so garbage
// and a truncated last event are errors naming the byte offset, never silently skipped.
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

// Calls on_event for every event in order and returns their number. InputError naming the file
// (and the byte offset) when it cannot be read, is empty, does not start with an LCM event, has
// bytes that are not an event, or ends in a truncated event.
std::int64_t ReadEventLog(const std::string& path,
                          const std::function<void(const LoggedEvent&)>& on_event);

}  // namespace nhms
