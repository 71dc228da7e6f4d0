#include "nhms/transport/event_log_reader.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>
#include <vector>

#include "nhms/core/errors.h"
#include "nhms/core/input_file.h"

namespace nhms {
namespace {

// An event: sync word, event number, timestamp, channel length, data length (all big-endian),
// then the channel's bytes and the data's (lcm/eventlog.c).
constexpr std::uint32_t kSyncWord = 0xEDA1DA01;
constexpr std::int64_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;
constexpr std::int32_t kMaxChannelBytes = 1000;  // LCM's own reader refuses longer ones

std::uint64_t BigEndian(const std::uint8_t* bytes, int n) {
  std::uint64_t value = 0;
  for (int i = 0; i < n; ++i) value = (value << 8) | bytes[i];
  return value;
}

class LogReader {
 public:
  LogReader(const std::string& path, std::int64_t size) : path_(path), size_(size) {
    file_.reset(std::fopen(path.c_str(), "rb"));
    if (!file_) throw InputError(path + ": cannot open LCM log: " + std::strerror(errno));
  }

  EventLogExtent ReadAll(const std::function<void(const LoggedEvent&)>& on_event) {
    std::uint8_t header[kHeaderBytes];
    std::string channel;
    std::vector<std::uint8_t> data;
    while (offset_ < size_) {
      const std::int64_t available = size_ - offset_;
      const int head = static_cast<int>(std::min<std::int64_t>(available, kHeaderBytes));
      Read(header, head);
      if (!StartsWithSync(header, head)) Corrupt(At() + " does not start an event");
      if (head < kHeaderBytes) return Truncated();
      const auto channel_bytes = static_cast<std::int32_t>(BigEndian(header + 20, 4));
      const auto data_bytes = static_cast<std::int32_t>(BigEndian(header + 24, 4));
      if (channel_bytes <= 0 || channel_bytes >= kMaxChannelBytes || data_bytes < 0) {
        Corrupt("the event at " + At() + " has a channel length of " +
                std::to_string(channel_bytes) + " and a data length of " +
                std::to_string(data_bytes) + " bytes");
      }
      if (kHeaderBytes + channel_bytes + data_bytes > available) return Truncated();
      channel.resize(static_cast<std::size_t>(channel_bytes));
      data.resize(static_cast<std::size_t>(data_bytes));
      Read(reinterpret_cast<std::uint8_t*>(channel.data()), channel_bytes);
      Read(data.data(), data_bytes);
      on_event(LoggedEvent{static_cast<std::int64_t>(BigEndian(header + 4, 8)),
                           static_cast<std::int64_t>(BigEndian(header + 12, 8)), channel,
                           data.data(), data_bytes, offset_});
      offset_ += kHeaderBytes + channel_bytes + data_bytes;
      ++events_;
    }
    return {events_, offset_, 0};
  }

 private:
  // The first `n` bytes are (a prefix of) the sync word.
  static bool StartsWithSync(const std::uint8_t* bytes, int n) {
    for (int i = 0; i < std::min(n, 4); ++i) {
      if (bytes[i] != static_cast<std::uint8_t>(kSyncWord >> (24 - 8 * i))) return false;
    }
    return true;
  }

  void Read(std::uint8_t* into, std::int64_t n) {
    if (n > 0 && std::fread(into, 1, static_cast<std::size_t>(n), file_.get()) !=
                     static_cast<std::size_t>(n)) {
      throw InputError(path_ + ": reading the LCM log failed at byte " + std::to_string(offset_));
    }
  }

  std::string At() const { return "byte " + std::to_string(offset_); }
  std::string EventsBefore() const {
    return " (" + std::to_string(events_) + " events read before it)";
  }

  [[noreturn]] void Corrupt(const std::string& what) const {
    if (events_ == 0) {
      throw InputError(path_ + ": not an LCM log (no event at byte 0 of " + std::to_string(size_) +
                       ")");
    }
    throw InputError(path_ + ": corrupt LCM log: " + what + EventsBefore());
  }
  // The event at offset_ is cut off by the end of the file: the log ends before it.
  EventLogExtent Truncated() const {
    if (events_ == 0) {
      throw InputError(path_ + ": truncated LCM log: its first event is cut off at byte " +
                       std::to_string(size_));
    }
    return {events_, offset_, size_ - offset_};
  }

  std::string path_;
  std::int64_t size_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_{nullptr, std::fclose};
  std::int64_t offset_ = 0;  // where the next event starts
  std::int64_t events_ = 0;
};

}  // namespace

EventLogExtent ReadEventLog(const std::string& path,
                            const std::function<void(const LoggedEvent&)>& on_event) {
  const std::int64_t size = RequireBoundedRegularFile(path, "LCM event log", kMaxEventLogBytes);
  if (size == 0) throw InputError(path + ": empty file, not an LCM log");
  return LogReader(path, size).ReadAll(on_event);
}

}  // namespace nhms
