#include "nhms/transport/message_key.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <openssl/rand.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

// A key file or pipe holds 64 digits and a newline; more than this is not a key, and is not read.
constexpr std::size_t kMostBytesRead = 2 * MessageKey::kBytes + 2;

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Up to kMostBytesRead bytes of `fd`, to its end; errno's text in `error` on failure.
bool ReadBounded(int fd, std::string& text, std::string& error) {
  char buffer[kMostBytesRead + 1];
  std::size_t got = 0;
  while (got < sizeof buffer) {
    const ssize_t n = read(fd, buffer + got, sizeof buffer - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = std::strerror(errno);
      return false;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  text.assign(buffer, got);
  return true;
}

// Makes the missing directories of `dir` with mode 0700 (its existing ones are left as they are).
void MakeDirectories(const std::string& dir, const std::string& for_file) {
  for (std::size_t slash = dir.find('/', 1);; slash = dir.find('/', slash + 1)) {
    const std::string prefix = dir.substr(0, slash);
    if (mkdir(prefix.c_str(), 0700) != 0 && errno != EEXIST) {
      throw InputError("key file " + for_file + ": cannot make the directory " + prefix + ": " +
                       std::strerror(errno));
    }
    if (slash == std::string::npos) return;
  }
}

// Writes a fresh key to a private temporary file beside `path` and links it in place: true if
// this call made `path`, false if another program had made it first.
bool CreateKeyFile(const std::string& path, bool make_directories) {
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "."
                          : slash == 0               ? "/"
                                                     : path.substr(0, slash);
  struct stat info {};
  if (make_directories && stat(dir.c_str(), &info) != 0) MakeDirectories(dir, path);
  if (stat(dir.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) {
    throw InputError("key file " + path + ": its directory " + dir + " does not exist");
  }
  const std::string temporary = path + ".new." + std::to_string(getpid());
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    throw InputError("key file " + path + ": cannot create " + temporary + ": " +
                     std::strerror(errno));
  }
  const std::string text = MessageKey::Fresh().Hex() + "\n";
  const bool written =
      write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && fsync(fd) == 0;
  const int write_error = errno;
  close(fd);
  if (!written) {
    unlink(temporary.c_str());
    throw InputError("key file " + path + ": cannot write " + temporary + ": " +
                     std::strerror(write_error));
  }
  // link() refuses to replace: of two programs creating the file at once, one key wins.
  const bool linked = link(temporary.c_str(), path.c_str()) == 0;
  const int link_error = errno;
  unlink(temporary.c_str());
  if (!linked && link_error != EEXIST) {
    throw InputError("key file " + path + ": cannot create it: " + std::strerror(link_error));
  }
  return linked;
}

}  // namespace

MessageKey MessageKey::Fresh() {
  MessageKey key;
  if (RAND_bytes(key.bytes_.data(), static_cast<int>(key.bytes_.size())) != 1) {
    throw RuntimeFault("cannot draw a message key: OpenSSL's random source failed");
  }
  return key;
}

MessageKey MessageKey::FromHex(std::string_view text, const std::string& source) {
  if (!text.empty() && text.back() == '\n') text.remove_suffix(1);
  MessageKey key;
  bool valid = text.size() == 2 * kBytes;
  for (std::size_t i = 0; valid && i < kBytes; ++i) {
    const int high = HexDigit(text[2 * i]);
    const int low = HexDigit(text[2 * i + 1]);
    valid = high >= 0 && low >= 0;
    key.bytes_[i] = static_cast<std::uint8_t>(high * 16 + low);
  }
  if (!valid) {
    throw InputError(source +
                     ": does not hold a message key (64 hexadecimal digits and at most "
                     "a newline, " +
                     std::to_string(text.size()) + " bytes found)");
  }
  return key;
}

std::string MessageKey::Hex() const {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text;
  for (const std::uint8_t byte : bytes_) {
    text += kDigits[byte >> 4];
    text += kDigits[byte & 0xf];
  }
  return text;
}

std::string DefaultKeyFilePath() {
  const char* config = std::getenv("XDG_CONFIG_HOME");
  if (config != nullptr && config[0] == '/') return std::string(config) + "/nhms/key";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] == '/') return std::string(home) + "/.config/nhms/key";
  throw InputError(
      "no key file: neither $XDG_CONFIG_HOME nor $HOME names an absolute directory "
      "(give one with --key FILE)");
}

MessageKey LoadOrCreateKeyFile(const std::string& path, bool make_directories, bool* created) {
  *created = false;
  int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0 && errno == ENOENT) {
    *created = CreateKeyFile(path, make_directories);
    fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  }
  if (fd < 0) throw InputError("key file " + path + ": cannot open it: " + std::strerror(errno));
  struct stat info {};
  std::string text;
  std::string error;
  const bool stated = fstat(fd, &info) == 0;
  const bool regular = stated && S_ISREG(info.st_mode);
  const bool read_all = regular && ReadBounded(fd, text, error);
  close(fd);
  if (!regular) throw InputError("key file " + path + ": not a regular file");
  if (info.st_uid != geteuid()) {
    throw InputError("key file " + path + ": owned by another user (uid " +
                     std::to_string(info.st_uid) + "): a key must be its user's own");
  }
  if ((info.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(info.st_mode & 07777));
    throw InputError("key file " + path + ": mode " + mode +
                     " lets other users read or change it: chmod 600 " + path);
  }
  if (!read_all) throw InputError("key file " + path + ": cannot read it: " + error);
  return MessageKey::FromHex(text, "key file " + path);
}

MessageKey ReadKeyFromDescriptor(int fd, const std::string& source) {
  std::string text;
  std::string error;
  if (fcntl(fd, F_GETFD) < 0)
    throw InputError(source + ": descriptor " + std::to_string(fd) + " is not open");
  const bool read_all = ReadBounded(fd, text, error);
  close(fd);
  if (!read_all)
    throw InputError(source + ": cannot read descriptor " + std::to_string(fd) + ": " + error);
  return MessageKey::FromHex(text, source);
}

}  // namespace nhms
