#include "nhms/transport/event_log_writer.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <lcm/lcm-cpp.hpp>

#include "nhms/core/errors.h"

namespace nhms {

namespace {

OutputFile CreateOutput(const std::string& path) {
  try {
    return OutputFile(path);
  } catch (const RuntimeFault& e) {
    throw InputError(path + ": cannot write LCM log: " + e.what());
  }
}

}  // namespace

EventLogWriter::EventLogWriter(const std::string& path)
    : path_(path),
      output_(CreateOutput(path)),
      log_(std::make_unique<lcm::LogFile>(output_.temporary_path(), "w")) {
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
    throw RuntimeFault(path_ + ": writing the LCM log failed after " + std::to_string(events_) +
                       " events: " + std::strerror(errno));
  }
  ++events_;
}

void EventLogWriter::Close() {
  if (std::fflush(log_->getFilePtr()) != 0) {
    throw RuntimeFault(path_ + ": writing the LCM log failed: " + std::strerror(errno));
  }
  log_.reset();
  output_.Commit();
}

void EventLogWriter::Flush() {
  if (std::fflush(log_->getFilePtr()) != 0) {
    throw RuntimeFault(path_ + ": writing the LCM log failed: " + std::strerror(errno));
  }
}

}  // namespace nhms
