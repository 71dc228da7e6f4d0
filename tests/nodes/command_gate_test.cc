// The sim's command gate (nodes/command_gate.h): its verdict on each command against the sensor
// messages sent and the commands taken, and its isolation to one paired controller.
#include "nhms/nodes/command_gate.h"

#include <chrono>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"

#include "nodes/loop_over_memq.h"

namespace nhms {
namespace {

using namespace std::chrono_literals;

TEST(CommandGateTest, JudgesEachCommandAgainstTheSensorsSentAndTheCommandsTaken) {
  CommandGate gate(10.0, kGateSim, 50ms);
  const Clock::time_point now = Clock::now();
  EXPECT_EQ(gate.Judge(Command(0, 1.0), now), CommandVerdict::kForeign);  // nothing published yet
  gate.SensorPublished(0);
  EXPECT_EQ(gate.Judge(Command(0, 1.0), now), CommandVerdict::kOnTime);
  EXPECT_EQ(gate.Judge(Command(0, 1.0), now), CommandVerdict::kStale);    // the answer to a repeat
  EXPECT_EQ(gate.Judge(Command(1, 1.0), now), CommandVerdict::kForeign);  // sensor 1 not sent
  EXPECT_EQ(gate.Judge(Command(-1, 1.0), now), CommandVerdict::kForeign);
  gate.SensorPublished(1);
  gate.SensorPublished(2);
  EXPECT_EQ(gate.Judge(Command(1, 2.0), now), CommandVerdict::kLate);  // one period behind, first
  EXPECT_EQ(gate.Judge(Command(0, 2.0), now), CommandVerdict::kOutOfOrder);
  EXPECT_EQ(gate.Judge(Command(2, 10.0), now), CommandVerdict::kOnTime);  // |u| = u_max is in range
  gate.SensorPublished(3);
  gate.SensorPublished(4);
  gate.SensorPublished(5);
  EXPECT_EQ(gate.Judge(Command(3, 0.0), now), CommandVerdict::kStale);  // two periods behind
  EXPECT_EQ(gate.Judge(Command(5, kNaN), now), CommandVerdict::kNonFinite);
  EXPECT_EQ(gate.Judge(Command(5, 0.0, kInf), now), CommandVerdict::kNonFinite);
  EXPECT_EQ(gate.Judge(Command(5, -kInf), now), CommandVerdict::kNonFinite);
  EXPECT_EQ(gate.Judge(Command(5, 10.5), now), CommandVerdict::kOutOfRange);
  EXPECT_EQ(gate.Judge(Command(5, -1e9), now), CommandVerdict::kOutOfRange);
  EXPECT_EQ(gate.Judge(Command(5, -9.99), now), CommandVerdict::kOnTime);  // refusals took nothing

  const CommandCounts& c = gate.counts();
  EXPECT_EQ(c.received, 15);
  EXPECT_EQ(c.on_time, 3);
  EXPECT_EQ(c.late, 1);
  EXPECT_EQ(c.stale, 2);
  EXPECT_EQ(c.out_of_order, 1);
  EXPECT_EQ(c.foreign, 3);
  EXPECT_EQ(c.non_finite, 3);
  EXPECT_EQ(c.out_of_range, 2);
  EXPECT_EQ(c.received, c.on_time + c.late + c.stale + c.out_of_order + c.foreign + c.non_finite +
                            c.out_of_range + c.for_other_sim + c.unpaired);
}

// Isolation: the first controller taken is the partner; another is refused and counted until
// the partner has been silent past the takeover time; a command for another sim never counts.
TEST(CommandGateTest, ObeysOnlyThePairedControllerUntilItFallsSilent) {
  CommandGate gate(10.0, kGateSim, 50ms);
  const Clock::time_point t0 = Clock::now();
  gate.SensorPublished(0);
  EXPECT_EQ(gate.partner(), 0);
  EXPECT_EQ(gate.Judge(Command(0, 1.0, 0, kGateSim, kCtrlB), t0), CommandVerdict::kOnTime);
  EXPECT_EQ(gate.partner(), kCtrlB) << "the first one taken pairs";
  gate.SensorPublished(1);
  EXPECT_EQ(gate.Judge(Command(1, 1.0, 0, kGateSim, kCtrlA), t0 + 1ms), CommandVerdict::kUnpaired);
  EXPECT_EQ(gate.Judge(Command(1, 1.0, 0, 0x2222, kCtrlB), t0 + 1ms), CommandVerdict::kForOtherSim);
  EXPECT_EQ(gate.Judge(Command(1, 1.0, 0, kGateSim, kCtrlB), t0 + 2ms), CommandVerdict::kOnTime);
  gate.ReleaseSilentPartner(t0 + 2ms + 50ms);
  EXPECT_EQ(gate.partner(), kCtrlB) << "silent for the takeover time, not longer";
  gate.SensorPublished(2);
  EXPECT_EQ(gate.Judge(Command(2, 1.0, 0, kGateSim, kCtrlA), t0 + 40ms), CommandVerdict::kUnpaired)
      << "refused commands do not reset the partner's silence";
  gate.ReleaseSilentPartner(t0 + 2ms + 51ms);
  EXPECT_EQ(gate.partner(), 0);
  EXPECT_EQ(gate.Judge(Command(2, 1.0, 0, kGateSim, kCtrlA), t0 + 60ms), CommandVerdict::kOnTime);
  EXPECT_EQ(gate.partner(), kCtrlA) << "the next one took over";
  EXPECT_EQ(gate.counts().unpaired, 2);
  EXPECT_EQ(gate.counts().for_other_sim, 1);
  gate.Reset();
  EXPECT_EQ(gate.partner(), 0);
}

TEST(CommandGateTest, RefusesAMeaninglessRange) {
  EXPECT_THROW(CommandGate(0.0, kGateSim, 50ms), InputError);
  EXPECT_THROW(CommandGate(kNaN, kGateSim, 50ms), InputError);
  EXPECT_THROW(CommandGate(10.0, kGateSim, 0ms), InputError);
}

}  // namespace
}  // namespace nhms
