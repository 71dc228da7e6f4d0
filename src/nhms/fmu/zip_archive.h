#pragma once
// An FMU is a ZIP archive: this writes one, its members stored uncompressed (CRC-32 from zlib).

#include <string>
#include <vector>

namespace nhms {

struct ZipMember {
  std::string name;  // path inside the archive, "/" separated, e.g. "binaries/linux64/x.so"
  std::string bytes;
};

// Writes the archive to `path` (replacing it); InputError naming the path if it cannot be written.
void WriteZipArchive(const std::string& path, const std::vector<ZipMember>& members);

}  // namespace nhms
