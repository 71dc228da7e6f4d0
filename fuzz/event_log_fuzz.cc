// ReadEventLog (nhms-report LOG) on an arbitrary file: either every byte belongs to an event, in
// order, each inside the file, but for a cut-off last event that the extent reports, or one
// InputError line naming the file (empty, not a log, first event cut off, corrupt). LCM's own
// reader does the parsing; this is the file it is given.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

#include "nhms/core/errors.h"
#include "nhms/transport/event_log_reader.h"

#include "fuzz_check.h"

namespace {

// One scratch file per fuzzing process, rewritten for every input.
const std::string& ScratchPath() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string pattern = std::string(dir != nullptr ? dir : "/tmp") + "/nhms_fuzz_log_XXXXXX";
    const int fd = mkstemp(pattern.data());
    NHMS_FUZZ_CHECK(fd >= 0, "mkstemp");
    close(fd);
    return pattern;
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = ScratchPath();
  std::FILE* file = std::fopen(path.c_str(), "wb");
  NHMS_FUZZ_CHECK(file != nullptr, path);
  NHMS_FUZZ_CHECK(std::fwrite(data, 1, size, file) == size, path);
  std::fclose(file);

  const auto file_size = static_cast<std::int64_t>(size);
  std::int64_t next = 0;  // where the next event must start
  try {
    const nhms::EventLogExtent extent =
        nhms::ReadEventLog(path, [&](const nhms::LoggedEvent& event) {
          NHMS_FUZZ_CHECK(event.offset == next, "event not where the previous one ended");
          NHMS_FUZZ_CHECK(event.size >= 0, "negative size");
          next = event.offset + 28 + static_cast<std::int64_t>(event.channel.size()) + event.size;
          NHMS_FUZZ_CHECK(next <= file_size, "event beyond the end of the file");
        });
    NHMS_FUZZ_CHECK(extent.intact_bytes == next, "the intact part is not the events read");
    NHMS_FUZZ_CHECK(next + extent.lost_bytes == file_size, "bytes after the last event unreported");
  } catch (const nhms::InputError& e) {
    nhms::fuzz::CheckOneLineNaming(e.what(), path);
  }
  return 0;
}
