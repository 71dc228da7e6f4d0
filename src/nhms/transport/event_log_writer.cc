#include "nhms/transport/event_log_writer.h"

#include <lcm/lcm-cpp.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "nhms/core/errors.h"

namespace nhms {

EventLogWriter::EventLogWriter(const std::string& path)
    : path_(path), log_(std::make_unique<lcm::LogFile>(path, "w")) {
  if (!log_->good()) {
    throw InputError(path + ": cannot write LCM log: " + std::strerror(errno));
  }
}

EventLogWriter::~EventLogWriter() = default;

void EventLogWriter::WriteBytes(const std::string& channel, std::int64_t timestamp_us,
                                const void* data, int size) {
  lcm::LogEvent event;
  event.timestamp = timestamp_us;
  event.channel = channel;
  event.datalen = size;
  event.data = const_cast<void*>(data);  // LogFile only reads it
  if (log_->writeEvent(&event) != 0) {
    throw InputError(path_ + ": writing the LCM log failed after " + std::to_string(events_) +
                     " events: " + std::strerror(errno));
  }
  ++events_;
}

void EventLogWriter::Flush() {
  if (std::fflush(log_->getFilePtr()) != 0) {
    throw InputError(path_ + ": writing the LCM log failed: " + std::strerror(errno));
  }
}

}  // namespace nhms
