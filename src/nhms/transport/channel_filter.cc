#include "nhms/transport/channel_filter.h"

#include <cstdint>

#include <linux/filter.h>
#include <sys/socket.h>

namespace nhms {
namespace {

constexpr std::uint32_t kShortMessageMagic = 0x4c433032;  // "LC02", LCM's unfragmented message
constexpr std::uint32_t kMagicOffset = 8;                 // after the UDP header
constexpr std::uint32_t kChannelOffset = 16;              // after magic and seqno
constexpr std::uint32_t kPass = 0x40000;                  // keep up to this many bytes: all
constexpr std::size_t kMaxJump = 255;                     // classic BPF's conditional jump range

sock_filter Statement(std::uint16_t code, std::uint32_t k) { return BPF_STMT(code, k); }
sock_filter Jump(std::uint16_t code, std::uint32_t k, std::uint8_t jt, std::uint8_t jf) {
  return BPF_JUMP(code, k, jt, jf);
}

// Compares the packet with `channel` and its NUL; passes it on a match, else falls through to the
// next block. The length check first: a load past the packet's end would drop it outright.
bool AppendChannelBlock(std::vector<sock_filter>& program, const std::string& channel) {
  std::string name = channel;
  name.push_back('\0');
  std::vector<sock_filter> block;
  block.push_back(Statement(BPF_LD | BPF_W | BPF_LEN, 0));
  block.push_back(Jump(BPF_JMP | BPF_JGE | BPF_K,
                       kChannelOffset + static_cast<std::uint32_t>(name.size()), 0, 0));
  std::size_t at = 0;
  while (at < name.size()) {
    const std::size_t width = name.size() - at >= 4 ? 4 : name.size() - at >= 2 ? 2 : 1;
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < width; ++i) {
      value = (value << 8) | static_cast<std::uint8_t>(name[at + i]);  // BPF loads big-endian
    }
    const std::uint16_t size = width == 4 ? BPF_W : width == 2 ? BPF_H : BPF_B;
    block.push_back(
        Statement(BPF_LD | size | BPF_ABS, kChannelOffset + static_cast<std::uint32_t>(at)));
    block.push_back(Jump(BPF_JMP | BPF_JEQ | BPF_K, value, 0, 0));
    at += width;
  }
  block.push_back(Statement(BPF_RET | BPF_K, kPass));
  // Every conditional jump's false branch leaves the block.
  for (std::size_t i = 0; i < block.size(); ++i) {
    if (BPF_CLASS(block[i].code) != BPF_JMP) continue;
    const std::size_t skip = block.size() - i - 1;
    if (skip > kMaxJump) return false;
    block[i].jf = static_cast<std::uint8_t>(skip);
  }
  program.insert(program.end(), block.begin(), block.end());
  return true;
}

}  // namespace

bool SetChannelFilter(int fd, const std::vector<std::string>& channels, bool pass_all) {
  if (pass_all) {
    int unused = 0;
    setsockopt(fd, SOL_SOCKET, SO_DETACH_FILTER, &unused, sizeof unused);  // ENOENT if none
    return true;
  }
  std::vector<sock_filter> program{
      Statement(BPF_LD | BPF_W | BPF_ABS, kMagicOffset),
      Jump(BPF_JMP | BPF_JEQ | BPF_K, kShortMessageMagic, 1, 0),
      Statement(BPF_RET | BPF_K, kPass),  // not a short LCM message: LCM judges it
  };
  for (const std::string& channel : channels) {
    if (!AppendChannelBlock(program, channel)) return false;
  }
  program.push_back(Statement(BPF_RET | BPF_K, 0));  // a channel nobody here subscribes to
  if (program.size() > BPF_MAXINSNS) return false;
  sock_fprog fprog{static_cast<unsigned short>(program.size()), program.data()};
  return setsockopt(fd, SOL_SOCKET, SO_ATTACH_FILTER, &fprog, sizeof fprog) == 0;
}

}  // namespace nhms
