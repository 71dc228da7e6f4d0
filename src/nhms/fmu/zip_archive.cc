#include "nhms/fmu/zip_archive.h"

#include <cstdint>
#include <fstream>
#include <stdexcept>

#include <zlib.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

// Little-endian fields of the ZIP format (PKWARE APPNOTE 4.3.7, 4.3.12, 4.3.16).
void Put16(std::string& out, std::uint32_t x) {
  out += static_cast<char>(x & 0xff);
  out += static_cast<char>((x >> 8) & 0xff);
}

void Put32(std::string& out, std::uint32_t x) {
  Put16(out, x & 0xffff);
  Put16(out, x >> 16);
}

constexpr std::uint32_t kLocalHeader = 0x04034b50, kCentralHeader = 0x02014b50,
                        kEndOfCentralDirectory = 0x06054b50;
constexpr std::uint32_t kVersion = 20;      // 2.0: plain stored members
constexpr std::uint32_t kDosDate = 0x5a21;  // 2025-01-01, 00:00: a fixed date, same bytes each run
constexpr std::uint32_t kUnixMadeBy = 3 << 8;

}  // namespace

void WriteZipArchive(const std::string& path, const std::vector<ZipMember>& members) {
  std::string archive, directory;
  for (const ZipMember& m : members) {
    if (m.bytes.size() >= 0xffffffffu || m.name.size() > 0xffff || archive.size() >= 0xffffffffu) {
      throw std::length_error("WriteZipArchive: a member beyond ZIP's 32-bit sizes");
    }
    const auto size = static_cast<std::uint32_t>(m.bytes.size());
    const auto crc = static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(m.bytes.data()), static_cast<uInt>(size)));
    const auto offset = static_cast<std::uint32_t>(archive.size());
    Put32(archive, kLocalHeader);
    Put16(archive, kVersion);
    Put16(archive, 0);  // flags
    Put16(archive, 0);  // stored
    Put16(archive, 0);  // time
    Put16(archive, kDosDate);
    Put32(archive, crc);
    Put32(archive, size);
    Put32(archive, size);
    Put16(archive, static_cast<std::uint32_t>(m.name.size()));
    Put16(archive, 0);  // extra field
    archive += m.name;
    archive += m.bytes;

    Put32(directory, kCentralHeader);
    Put16(directory, kUnixMadeBy | kVersion);
    Put16(directory, kVersion);
    Put16(directory, 0);
    Put16(directory, 0);
    Put16(directory, 0);
    Put16(directory, kDosDate);
    Put32(directory, crc);
    Put32(directory, size);
    Put32(directory, size);
    Put16(directory, static_cast<std::uint32_t>(m.name.size()));
    Put16(directory, 0);               // extra field
    Put16(directory, 0);               // comment
    Put16(directory, 0);               // disk
    Put16(directory, 0);               // internal attributes
    Put32(directory, 0100644u << 16);  // external: a regular file, rw-r--r--
    Put32(directory, offset);
    directory += m.name;
  }
  const auto directory_offset = static_cast<std::uint32_t>(archive.size());
  archive += directory;
  Put32(archive, kEndOfCentralDirectory);
  Put16(archive, 0);
  Put16(archive, 0);
  Put16(archive, static_cast<std::uint32_t>(members.size()));
  Put16(archive, static_cast<std::uint32_t>(members.size()));
  Put32(archive, static_cast<std::uint32_t>(directory.size()));
  Put32(archive, directory_offset);
  Put16(archive, 0);  // comment

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(archive.data(), static_cast<std::streamsize>(archive.size()));
  out.close();
  if (!out) throw InputError(path + ": cannot write the FMU");
}

}  // namespace nhms
