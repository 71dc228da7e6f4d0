#pragma once
// Reads an LCM event log (the stock format of lcm-logger and lcm::LogFile) event by event, with
// LCM's own reader, and refuses a file that is not one whole log: every byte must belong to an
// event, so garbage between events and a truncated last event are errors, not silently skipped.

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
// (and the byte offset) when it cannot be opened, is empty, holds no LCM event, has bytes that
// are not an event, or ends in a truncated event.
std::int64_t ReadEventLog(const std::string& path,
                          const std::function<void(const LoggedEvent&)>& on_event);

}  // namespace nhms
