#include "nhms/core/input_file.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

std::string Megabytes(std::int64_t bytes) {
  return bytes >= (1ll << 30) ? std::to_string(bytes >> 30) + " GiB"
                              : std::to_string(bytes >> 20) + " MiB";
}

[[noreturn]] void TooLarge(const std::string& path, const std::string& what,
                           std::int64_t max_bytes) {
  throw InputError(path + ": more than " + Megabytes(max_bytes) + " (the " + what +
                   " limit, docs/interfaces.md, Input limits)");
}

void RequireNoDirectory(const std::string& path, const std::string& what, const struct stat& st) {
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory (" + what + " expected)");
}

}  // namespace

std::string ReadBoundedFile(const std::string& path, const std::string& what,
                            std::int64_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open the " + what + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int error = errno;
    ::close(fd);
    throw InputError(path + ": cannot read the " + what + ": " + std::strerror(error));
  }
  try {
    RequireNoDirectory(path, what, st);
    if (S_ISREG(st.st_mode) && st.st_size > max_bytes) TooLarge(path, what, max_bytes);
  } catch (...) {
    ::close(fd);
    throw;
  }
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw InputError(path + ": reading the " + what + " failed: " + std::strerror(error));
    }
    if (n == 0) break;
    if (static_cast<std::int64_t>(text.size()) + n > max_bytes) {
      ::close(fd);
      TooLarge(path, what, max_bytes);
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

std::int64_t RequireBoundedRegularFile(const std::string& path, const std::string& what,
                                       std::int64_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw InputError(path + ": cannot read the " + what + ": " + std::strerror(errno));
  }
  RequireNoDirectory(path, what, st);
  if (!S_ISREG(st.st_mode)) {
    throw InputError(path + ": not a regular file (a device or a pipe; " + what + " expected)");
  }
  if (st.st_size > max_bytes) TooLarge(path, what, max_bytes);
  return st.st_size;
}

}  // namespace nhms
