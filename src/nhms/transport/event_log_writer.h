#pragma once
// Writes an LCM event log in the stock format (lcm::LogFile, as lcm-logger writes it), so
// lcm-logplayer, lcm-spy and nhms-report read what nhms-run records.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "nhms/core/output_file.h"

namespace lcm {
class LogFile;
}

namespace nhms {

class EventLogWriter {
 public:
  // Writes under a temporary name beside `path` (core/output_file.h); InputError naming the
  // path if that cannot be created.
  explicit EventLogWriter(const std::string& path);
  // Without Close(), the temporary file is removed: a run that fails leaves what was at path.
  ~EventLogWriter();
  EventLogWriter(const EventLogWriter&) = delete;
  EventLogWriter& operator=(const EventLogWriter&) = delete;

  // timestamp_us: the event's time (lcm-logger: wall clock at receipt). RuntimeFault naming the
  // file if the write fails (e.g. disk full).
  void WriteBytes(const std::string& channel, std::int64_t timestamp_us, const void* data,
                  int size);

  template <class Msg>
  void Write(const std::string& channel, std::int64_t timestamp_us, const Msg& message) {
    buffer_.resize(static_cast<std::size_t>(message.getEncodedSize()));
    const int size = message.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
    WriteBytes(channel, timestamp_us, buffer_.data(), size);
  }

  // Flushes what was written to the file; RuntimeFault naming it if that fails.
  void Flush();

  // Flushes and renames the log onto its path. RuntimeFault naming it if that fails.
  void Close();

  const std::string& path() const { return path_; }
  std::int64_t events() const { return events_; }

 private:
  std::string path_;
  OutputFile output_;  // the temporary file lcm::LogFile writes by its name
  std::unique_ptr<lcm::LogFile> log_;
  std::vector<std::uint8_t> buffer_;  // reused encode buffer
  std::int64_t events_ = 0;
};

}  // namespace nhms
