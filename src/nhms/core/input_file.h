#pragma once
// Every file a program reads, bounded (docs/interfaces.md, "Input limits"): a file that never ends
// (/dev/zero under a .csv name) or a directory is refused in one line naming it and the limit,
// before a parser sees it, instead of being read until memory runs out.

#include <cstdint>
#include <string>

namespace nhms {

// The limits, bytes. Far above what the project's own files need (the paper scenario's CSV at
// 200 Hz over the longest run, 5000 s, is 36 MB; a config or spec a few kB; the model 20 kB).
inline constexpr std::int64_t kMaxCsvBytes = 64ll << 20;       // scenario and open-loop CSV
inline constexpr std::int64_t kMaxYamlBytes = 1ll << 20;       // controller configs, sweep specs
inline constexpr std::int64_t kMaxModelBytes = 16ll << 20;     // an MJCF model
inline constexpr std::int64_t kMaxEventLogBytes = 16ll << 30;  // an LCM event log

// The whole of `path`, at most max_bytes. InputError "PATH: ..." naming `what` (e.g. "scenario
// CSV") when it does not exist, is a directory, cannot be read or holds more than max_bytes
// (read up to the limit only: a device or pipe that never ends costs max_bytes, not memory).
std::string ReadBoundedFile(const std::string& path, const std::string& what,
                            std::int64_t max_bytes);

// For a file another library opens by name (MuJoCo's parser, the LCM log reader): InputError as
// ReadBoundedFile's unless `path` is a regular file of at most max_bytes. Its size.
std::int64_t RequireBoundedRegularFile(const std::string& path, const std::string& what,
                                       std::int64_t max_bytes);

}  // namespace nhms
