#pragma once
// The secret that signs a rig's messages (docs/interfaces.md, authentication): 32 random bytes,
// written as 64 hexadecimal digits wherever it is stored or handed on. nhms-run draws a fresh one
// per run and gives it to its children on an inherited pipe ($NHMS_KEY_FD); a hand-started rig
// reads a key file of its user's, created on first use with mode 0600.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace nhms {

class MessageKey {
 public:
  static constexpr std::size_t kBytes = 32;

  // From the system's cryptographic random source (OpenSSL's RAND_bytes); RuntimeFault if it
  // has none.
  static MessageKey Fresh();
  // 64 hexadecimal digits, one trailing newline allowed; InputError naming `source` otherwise
  // (the text itself is never echoed: it may be a key).
  static MessageKey FromHex(std::string_view text, const std::string& source);

  std::string Hex() const;  // 64 lowercase hexadecimal digits
  const std::array<std::uint8_t, kBytes>& bytes() const { return bytes_; }

 private:
  MessageKey() = default;
  std::array<std::uint8_t, kBytes> bytes_{};
};

// ${XDG_CONFIG_HOME:-$HOME/.config}/nhms/key: the user's key file. InputError if neither
// variable names an absolute directory.
std::string DefaultKeyFilePath();

// The key in `path`. A file that does not exist is created with a fresh key, mode 0600 (with
// make_directories its missing directories too, 0700), atomically: two programs starting at once
// read the same key. *created says whether this call made it. InputError naming the file if it
// is not a regular file of this user's, is readable or writable by group or others, or holds
// anything but one key, or if its directory does not exist and may not be made.
MessageKey LoadOrCreateKeyFile(const std::string& path, bool make_directories, bool* created);

// The key nhms-run wrote into the pipe whose read end is `fd` (read to its end, then closed).
// InputError naming `source` if the descriptor is not open or does not hold one key.
MessageKey ReadKeyFromDescriptor(int fd, const std::string& source);

}  // namespace nhms
