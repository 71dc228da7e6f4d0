// Authenticated messages (docs/interfaces.md, authentication): the MAC's construction, what a
// subscription of an authenticated transport takes and refuses, and the key's sources (file, pipe).
#include <array>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nhms/core/errors.h"
#include "nhms/transport/in_process_transport.h"
#include "nhms/transport/message_authenticator.h"
#include "nhms/transport/message_key.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

#include "support/encode.h"
#include "support/temp_dir.h"

namespace nhms {
namespace {

using test::Encode;

const MessageKey& Key() {
  static const MessageKey key = MessageKey::FromHex(
      "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f", "test key");
  return key;
}

command_t Command(std::int64_t seq, double u) {
  command_t c{};
  c.utime = 5000 * seq;
  c.seq = seq;
  c.u = u;
  c.controller = "pi";
  c.controller_session = 42;
  c.sim_session = 7;
  return c;
}

// Every type's mac is its encoding's last 32 bytes: what the signature covers and replaces.
template <class Msg>
void ExpectMacLast(const char* name) {
  Msg message{};
  for (int i = 0; i < kMacBytes; ++i) message.mac[i] = static_cast<std::uint8_t>(0xa0 + i);
  const std::vector<std::uint8_t> bytes = Encode(message);
  ASSERT_GE(bytes.size(), static_cast<std::size_t>(kMacBytes + 8)) << name;
  for (int i = 0; i < kMacBytes; ++i) {
    EXPECT_EQ(bytes[bytes.size() - kMacBytes + i], 0xa0 + i) << name << " byte " << i;
  }
}

TEST(MessageAuthenticationTest, EveryNhmsTypeEndsInItsMac) {
  static_assert(kCarriesMac<sensor_t> && kCarriesMac<command_t> && kCarriesMac<sim_status_t> &&
                kCarriesMac<setpoint_t> && kCarriesMac<reference_t> &&
                kCarriesMac<controller_state_t> && kCarriesMac<plant_state_t>);
  ExpectMacLast<sensor_t>("sensor_t");
  ExpectMacLast<command_t>("command_t");
  ExpectMacLast<controller_state_t>("controller_state_t");
  ExpectMacLast<plant_state_t>("plant_state_t");
  ExpectMacLast<sim_status_t>("sim_status_t");
  ExpectMacLast<setpoint_t>("setpoint_t");
  ExpectMacLast<reference_t>("reference_t");
}

// The construction an outside controller reproduces with its standard library: HMAC-SHA-256 of
// channel, a zero byte and the bytes before the mac (here with OpenSSL's one-shot HMAC).
TEST(MessageAuthenticationTest, TheMacIsHmacSha256OfChannelZeroAndTheBytesBeforeIt) {
  std::vector<std::uint8_t> bytes = Encode(Command(3, 1.5));
  MessageAuthenticator authenticator(Key());
  authenticator.Sign("NHMS_COMMAND", bytes.data(), static_cast<int>(bytes.size()));

  std::vector<std::uint8_t> covered{'N', 'H', 'M', 'S', '_', 'C', 'O', 'M', 'M', 'A', 'N', 'D', 0};
  covered.insert(covered.end(), bytes.begin(), bytes.end() - kMacBytes);
  std::array<std::uint8_t, kMacBytes> expected{};
  unsigned length = 0;
  HMAC(EVP_sha256(), Key().bytes().data(), static_cast<int>(Key().bytes().size()), covered.data(),
       covered.size(), expected.data(), &length);
  ASSERT_EQ(length, static_cast<unsigned>(kMacBytes));
  EXPECT_TRUE(std::equal(expected.begin(), expected.end(), bytes.end() - kMacBytes));
  EXPECT_TRUE(authenticator.Verifies("NHMS_COMMAND", bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_FALSE(
      authenticator.Verifies("OTHER_COMMAND", bytes.data(), static_cast<int>(bytes.size())))
      << "a signed message moved to another channel";
}

class AuthenticatedTransportTest : public ::testing::Test {
 protected:
  AuthenticatedTransportTest() { transport.Authenticate(Key()); }

  void Send(const std::vector<std::uint8_t>& bytes) {
    transport.PublishBytes("NHMS_COMMAND", bytes.data(), static_cast<int>(bytes.size()));
    transport.Drain();
  }

  InProcessTransport transport;
};

TEST_F(AuthenticatedTransportTest, TakesSignedMessagesAndCountsEveryOtherOneWithItsClaim) {
  Subscription<command_t> commands(transport, "NHMS_COMMAND");
  std::vector<std::string> claims;
  commands.OnUnauthenticated([&](const std::string& channel, const command_t& c) {
    claims.push_back(channel + " " + c.controller);
  });

  transport.Publish("NHMS_COMMAND", Command(1, 1.0));  // signed by the transport
  transport.Drain();
  ASSERT_EQ(commands.received_count(), 1);
  EXPECT_EQ(commands.latest().u, 1.0);

  command_t forged = Command(2, 10.0);
  forged.controller = "forger";
  Send(Encode(forged));  // unsigned: its mac is zeros
  std::vector<std::uint8_t> other_key = Encode(forged);
  MessageAuthenticator(MessageKey::Fresh())
      .Sign("NHMS_COMMAND", other_key.data(), static_cast<int>(other_key.size()));
  Send(other_key);
  std::vector<std::uint8_t> altered = Encode(Command(3, 1.0));
  MessageAuthenticator(Key()).Sign("NHMS_COMMAND", altered.data(),
                                   static_cast<int>(altered.size()));
  altered[20] ^= 1;  // a bit of seq flipped after signing
  Send(altered);

  EXPECT_EQ(commands.received_count(), 1);
  EXPECT_EQ(commands.latest().u, 1.0) << "nothing unauthenticated became the latest";
  EXPECT_EQ(commands.unauthenticated_count(), 3);
  EXPECT_EQ(commands.undecodable_count(), 0);
  ASSERT_EQ(claims.size(), 3u);
  EXPECT_EQ(claims[0], "NHMS_COMMAND forger");
  EXPECT_EQ(claims[2], "NHMS_COMMAND pi");

  Send({1, 2, 3});  // does not decode: counted as before, not as unauthenticated
  EXPECT_EQ(commands.undecodable_count(), 1);
  EXPECT_EQ(commands.unauthenticated_count(), 3);
}

TEST(InsecureTransportTest, SignsAndChecksNothing) {
  InProcessTransport transport;
  EXPECT_FALSE(transport.authenticated());
  Subscription<command_t> commands(transport, "NHMS_COMMAND");
  transport.Publish("NHMS_COMMAND", Command(1, 1.0));
  std::vector<std::uint8_t> other_key = Encode(Command(2, 2.0));
  MessageAuthenticator(MessageKey::Fresh())
      .Sign("NHMS_COMMAND", other_key.data(), static_cast<int>(other_key.size()));
  transport.PublishBytes("NHMS_COMMAND", other_key.data(), static_cast<int>(other_key.size()));
  transport.Drain();
  EXPECT_EQ(commands.received_count(), 2);
  EXPECT_EQ(commands.unauthenticated_count(), 0);
}

TEST(MessageKeyTest, HexRoundTripsAndAnythingElseIsRefusedWithoutEchoingIt) {
  const MessageKey fresh = MessageKey::Fresh();
  EXPECT_EQ(MessageKey::FromHex(fresh.Hex() + "\n", "k").bytes(), fresh.bytes());
  EXPECT_NE(MessageKey::Fresh().bytes(), fresh.bytes());
  for (const std::string& bad : {std::string(""), fresh.Hex().substr(1), fresh.Hex() + "0",
                                 "zz" + fresh.Hex().substr(2), fresh.Hex() + "\n\n"}) {
    try {
      MessageKey::FromHex(bad, "key file K");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("key file K: does not hold a message key", 0), 0u)
          << e.what();
      if (bad.size() > 8) {
        EXPECT_EQ(std::string(e.what()).find(bad), std::string::npos);
      }
    }
  }
}

TEST(MessageKeyTest, AMissingKeyFileIsCreatedPrivateAndReadBackTheSame) {
  const test::TempDir dir;
  const std::string path = dir.Path("config/nhms/key");
  bool created = false;
  const MessageKey first = LoadOrCreateKeyFile(path, true, &created);
  EXPECT_TRUE(created);
  struct stat info {};
  ASSERT_EQ(stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u);
  ASSERT_EQ(stat(dir.Path("config/nhms").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0700u);
  const MessageKey again = LoadOrCreateKeyFile(path, true, &created);
  EXPECT_FALSE(created);
  EXPECT_EQ(again.bytes(), first.bytes());
}

TEST(MessageKeyTest, AKeyFileOthersCanReadOrThatHoldsNoKeyIsRefused) {
  const test::TempDir dir;
  bool created = false;
  const std::string open_to_all = dir.Write("open", MessageKey::Fresh().Hex() + "\n");
  chmod(open_to_all.c_str(), 0644);
  try {
    LoadOrCreateKeyFile(open_to_all, false, &created);
    ADD_FAILURE() << "a key file of mode 0644 was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mode 0644 lets other users read or change it: chmod "
                                         "600 " +
                                         open_to_all),
              std::string::npos)
        << e.what();
  }
  const std::string not_a_key = dir.Write("short", "abc\n");
  chmod(not_a_key.c_str(), 0600);
  EXPECT_THROW(LoadOrCreateKeyFile(not_a_key, false, &created), InputError);
  EXPECT_THROW(LoadOrCreateKeyFile(dir.Path(""), false, &created), InputError) << "a directory";
  EXPECT_THROW(LoadOrCreateKeyFile(dir.Path("no/such/key"), false, &created), InputError)
      << "a named key file's directory is never made";
}

TEST(MessageKeyTest, APipeHandsTheKeyOnAndIsClosedAfterwards) {
  const MessageKey key = MessageKey::Fresh();
  int ends[2];
  ASSERT_EQ(pipe(ends), 0);
  const std::string text = key.Hex() + "\n";
  ASSERT_EQ(write(ends[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(ends[1]);
  EXPECT_EQ(ReadKeyFromDescriptor(ends[0], "pipe").bytes(), key.bytes());
  EXPECT_THROW(ReadKeyFromDescriptor(ends[0], "pipe"), InputError) << "closed after reading";
}

}  // namespace
}  // namespace nhms
