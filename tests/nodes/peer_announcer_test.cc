#include "nhms/nodes/peer_announcer.h"

#include <chrono>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "nhms/transport/session_id.h"

namespace nhms {
namespace {

using namespace std::chrono_literals;

// Everything written to a temporary file so far.
std::string Contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text += static_cast<char>(c);
  return text;
}

TEST(PeerAnnouncer, SaysItWaitsAgainEveryFewSecondsThenPairedAndLost) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  PeerAnnouncer peer(out, "nhms-ctrl", "sim", "on NHMS_SENSOR (memq://)", 3s);
  const auto t0 = PeerAnnouncer::Clock::time_point{} + 100s;
  const std::int64_t sim = (std::int64_t{4321} << 32) | 0xabcd;
  peer.Update(0, t0);
  peer.Update(0, t0 + 2900ms);  // not yet
  peer.Update(0, t0 + 3s);
  peer.Update(0, t0 + 4s);
  peer.Update(0, t0 + 6100ms);
  peer.Update(sim, t0 + 7s);
  peer.Update(sim, t0 + 20s);  // paired: no reminders
  peer.Update(0, t0 + 21s);
  peer.Update(0, t0 + 23s);
  peer.Update(0, t0 + 24s);
  EXPECT_EQ(peer.peer(), 0);
  const std::string pid = DescribeSession(sim);
  EXPECT_EQ(Contents(out),
            "nhms-ctrl: waiting for a sim on NHMS_SENSOR (memq://)\n"
            "nhms-ctrl: still waiting for a sim on NHMS_SENSOR (memq://) (3 s)\n"
            "nhms-ctrl: still waiting for a sim on NHMS_SENSOR (memq://) (6 s)\n"
            "nhms-ctrl: paired with the sim (" +
                pid +
                ")\n"
                "nhms-ctrl: lost the sim (" +
                pid +
                ")\n"
                "nhms-ctrl: waiting for a sim on NHMS_SENSOR (memq://)\n"
                "nhms-ctrl: still waiting for a sim on NHMS_SENSOR (memq://) (3 s)\n");
  std::fclose(out);
}

TEST(PeerAnnouncer, APeerFromTheStartAndAChangeOfPeerAreSaid) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  PeerAnnouncer peer(out, "nhms-sim", "controller", "on NHMS_COMMAND (memq://)");
  const auto t0 = PeerAnnouncer::Clock::time_point{} + 100s;
  peer.Update(1 << 20, t0);
  peer.Update(2 << 20, t0 + 1s);
  EXPECT_EQ(Contents(out), "nhms-sim: paired with the controller (" + DescribeSession(1 << 20) +
                               ")\nnhms-sim: lost the controller (" + DescribeSession(1 << 20) +
                               ")\nnhms-sim: paired with the controller (" +
                               DescribeSession(2 << 20) + ")\n");
  std::fclose(out);
}

TEST(PeerAnnouncer, QuietSaysNothing) {
  PeerAnnouncer peer(nullptr, "nhms-sim", "controller", "on X");
  peer.Update(0);
  peer.Update(5);
  EXPECT_EQ(peer.peer(), 5);
}

}  // namespace
}  // namespace nhms
