#include "monitor/event_log_reader.h"

#include <lcm/lcm-cpp.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/errors.h"

namespace nhms {
namespace {

// Sync word, event number, timestamp, channel length, data length (lcm/eventlog.c).
constexpr std::int64_t kEventHeaderBytes = 4 + 8 + 8 + 4 + 4;
constexpr unsigned char kSyncWord[4] = {0xED, 0xA1, 0xDA, 0x01};  // big-endian 0xEDA1DA01

bool StartsWithSyncWord(std::FILE* file, std::int64_t offset) {
  unsigned char word[4] = {};
  return fseeko(file, offset, SEEK_SET) == 0 && std::fread(word, 1, 4, file) == 4 &&
         std::memcmp(word, kSyncWord, 4) == 0;
}

}  // namespace

std::int64_t ReadEventLog(const std::string& path,
                          const std::function<void(const LoggedEvent&)>& on_event) {
  std::error_code error;
  const auto file_size = static_cast<std::int64_t>(std::filesystem::file_size(path, error));
  if (error) throw InputError(path + ": cannot read LCM log: " + error.message());
  if (file_size == 0) throw InputError(path + ": empty file, not an LCM log");

  lcm::LogFile log(path, "r");
  if (!log.good()) throw InputError(path + ": cannot open LCM log: " + std::strerror(errno));
  std::FILE* file = log.getFilePtr();

  std::int64_t events = 0;
  std::int64_t offset = 0;  // where the next event must start
  for (;;) {
    const lcm::LogEvent* event = log.readNextEvent();
    if (event == nullptr) break;
    const std::int64_t end = ftello(file);
    const std::int64_t length = kEventHeaderBytes + static_cast<std::int64_t>(event->channel.size()) +
                                event->datalen;
    // LCM's reader scans forward to the next sync word; an event that did not start where the
    // previous one ended means bytes in between that are no event.
    if (end - length != offset) break;
    on_event(LoggedEvent{event->eventnum, event->timestamp, event->channel,
                         static_cast<const std::uint8_t*>(event->data), event->datalen, offset});
    offset = end;
    ++events;
  }
  if (offset == file_size) return events;
  if (events == 0) {
    throw InputError(path + ": not an LCM log (no event at byte 0 of " +
                     std::to_string(file_size) + ")");
  }
  const std::string read = " (" + std::to_string(events) + " events read before it)";
  if (StartsWithSyncWord(file, offset)) {
    throw InputError(path + ": truncated LCM log: the event at byte " + std::to_string(offset) +
                     " of " + std::to_string(file_size) + " is cut off" + read);
  }
  throw InputError(path + ": corrupt LCM log: the bytes at " + std::to_string(offset) +
                   " are not an event" + read);
}

}  // namespace nhms
