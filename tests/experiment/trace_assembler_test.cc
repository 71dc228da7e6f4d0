// TraceAssembler: the runs of the LCM loop rebuilt from its messages in any interleaving, with
// lockstep repeats, several runs per log and a controller taking over a running sim.
#include "nhms/experiment/trace_assembler.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace nhms {
namespace {

constexpr double kPeriod = 0.005;

sensor_t Sensor(std::int64_t seq) {
  SensorSample sample;
  sample.t = seq * kPeriod;
  sample.y = 1e-3 * seq + 1.0 / 3.0;  // one value per seq, to see which message a sample holds
  sample.v = -0.5 * seq;
  sample.p_a = 1e6 + seq;
  sample.p_b = 2e6 - seq;
  return ToSensorMessage(sample, seq);
}

controller_state_t State(std::int64_t seq, const std::string& controller) {
  ControllerState state;
  state.t = seq * kPeriod;
  state.reference.y = 1e-3 * seq;
  state.u = 0.01 * seq;
  state.p_l_desired = 1e5 * seq;
  return ToControllerStateMessage(state, seq, controller);
}

// One message of either stream, with the time it was received.
struct Event {
  bool sensor;
  std::int64_t seq;
  std::string controller;  // states only
  std::int64_t receive_utime;
};

void Feed(TraceAssembler& assembler, const std::vector<Event>& events) {
  for (const Event& e : events) {
    if (e.sensor) {
      assembler.AddSensor(Sensor(e.seq), e.receive_utime);
    } else {
      assembler.AddControllerState(State(e.seq, e.controller), e.receive_utime);
    }
  }
}

// A lockstep run as the wire carries it: sensor k, then controller state k, 1 ms apart.
std::vector<Event> LockstepRun(int samples, const std::string& controller,
                               std::int64_t start_utime = 1'000'000) {
  std::vector<Event> events;
  for (int k = 0; k < samples; ++k) {
    events.push_back({true, k, "", start_utime + 2000 * k});
    events.push_back({false, k, controller, start_utime + 2000 * k + 1000});
  }
  return events;
}

void ExpectSamplesInSeqOrder(const RunTrace& run, std::int64_t first_seq, std::size_t count) {
  ASSERT_EQ(run.samples.size(), count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t seq = first_seq + static_cast<std::int64_t>(i);
    const TraceSample& s = run.samples[i];
    EXPECT_EQ(s.sensor.t, seq * kPeriod) << "sample " << i;
    EXPECT_EQ(s.sensor.y, Sensor(seq).y) << "sample " << i;
    EXPECT_EQ(s.controller.u, 0.01 * seq) << "sample " << i;
    EXPECT_EQ(s.controller.t, s.sensor.t) << "sensor and controller state of one seq";
  }
}

TEST(TraceAssemblerTest, PairsSensorAndControllerStateOfEachSeq) {
  TraceAssembler assembler("lcm");
  Feed(assembler, LockstepRun(100, "casc-lugre"));
  const std::vector<RunTrace> runs = assembler.Traces();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].controller, "casc-lugre");
  EXPECT_EQ(runs[0].transport, "lcm");
  EXPECT_FALSE(runs[0].ideal_inner_loop);
  ExpectSamplesInSeqOrder(runs[0], 0, 100);
  EXPECT_DOUBLE_EQ(runs[0].wall_time_s, (2000 * 99 + 1000) * 1e-6);
  EXPECT_EQ(assembler.CountUnpaired(), 0);
  EXPECT_EQ(assembler.stats().duplicates, 0);
}

TEST(TraceAssemblerTest, AnyInterleavingGivesTheSameTrace) {
  TraceAssembler in_order("log");
  Feed(in_order, LockstepRun(200, "pi"));
  std::vector<Event> shuffled = LockstepRun(200, "pi");
  // Shuffle each stream's messages against the other's, keeping each stream's own order, as a
  // log of two senders may hold them.
  std::vector<Event> sensors, states;
  for (const Event& e : shuffled) (e.sensor ? sensors : states).push_back(e);
  std::mt19937 random(7);
  shuffled.clear();
  std::size_t i = 0, j = 0;
  while (i < sensors.size() || j < states.size()) {
    const bool take_sensor = j == states.size() || (i < sensors.size() && random() % 2 == 0);
    shuffled.push_back(take_sensor ? sensors[i++] : states[j++]);
  }
  // ...and one stream entirely ahead of the other.
  std::vector<Event> states_first = states;
  states_first.insert(states_first.end(), sensors.begin(), sensors.end());

  const std::vector<RunTrace> expected = in_order.Traces();
  ASSERT_EQ(expected.size(), 1u);
  ExpectSamplesInSeqOrder(expected[0], 0, 200);
  for (const std::vector<Event>* events : {&shuffled, &states_first}) {
    TraceAssembler assembler("log");
    Feed(assembler, *events);
    const std::vector<RunTrace> runs = assembler.Traces();
    ASSERT_EQ(runs.size(), 1u);
    ExpectSamplesInSeqOrder(runs[0], 0, 200);
    // The in-order trace, field by field of what the messages carry.
    EXPECT_EQ(runs[0].controller, expected[0].controller);
    ASSERT_EQ(runs[0].samples.size(), expected[0].samples.size());
    for (std::size_t k = 0; k < runs[0].samples.size(); ++k) {
      const TraceSample& got = runs[0].samples[k];
      const TraceSample& want = expected[0].samples[k];
      EXPECT_EQ(got.sensor.t, want.sensor.t) << "sample " << k;
      EXPECT_EQ(got.sensor.y, want.sensor.y) << "sample " << k;
      EXPECT_EQ(got.sensor.v, want.sensor.v) << "sample " << k;
      EXPECT_EQ(got.sensor.p_a, want.sensor.p_a) << "sample " << k;
      EXPECT_EQ(got.sensor.p_b, want.sensor.p_b) << "sample " << k;
      EXPECT_EQ(got.controller.t, want.controller.t) << "sample " << k;
      EXPECT_EQ(got.controller.u, want.controller.u) << "sample " << k;
      EXPECT_EQ(got.controller.p_l_desired, want.controller.p_l_desired) << "sample " << k;
      EXPECT_EQ(got.controller.reference.y, want.controller.reference.y) << "sample " << k;
    }
  }
}

TEST(TraceAssemblerTest, LockstepRepeatsAreKeptOnce) {
  std::vector<Event> events;
  for (int k = 0; k < 50; ++k) {
    const int sensor_copies = k % 7 == 0 ? 3 : 1;  // the sim repeated sensor k after a timeout
    for (int c = 0; c < sensor_copies; ++c) events.push_back({true, k, "casc", 10 * k});
    const int state_copies = k % 5 == 0 ? 2 : 1;  // the ctrl answered the repeat again
    for (int c = 0; c < state_copies; ++c) events.push_back({false, k, "casc", 10 * k + 1});
  }
  TraceAssembler assembler("lcm");
  Feed(assembler, events);
  const std::vector<RunTrace> runs = assembler.Traces();
  ASSERT_EQ(runs.size(), 1u);
  ExpectSamplesInSeqOrder(runs[0], 0, 50);
  EXPECT_EQ(assembler.stats().sensors, 50 + 2 * 8);         // k = 0, 7, ..., 49: 8 seqs x 2 more
  EXPECT_EQ(assembler.stats().controller_states, 50 + 10);  // k = 0, 5, ..., 45
  EXPECT_EQ(assembler.stats().duplicates, 2 * 8 + 10);
}

TEST(TraceAssemblerTest, SeqBackToZeroStartsANewRun) {
  std::vector<Event> events = LockstepRun(30, "casc-lugre", 1'000'000);
  const std::vector<Event> second = LockstepRun(20, "casc-lugre", 9'000'000);
  events.insert(events.end(), second.begin(), second.end());
  TraceAssembler assembler("log");
  Feed(assembler, events);
  const std::vector<RunTrace> runs = assembler.Traces();
  ASSERT_EQ(runs.size(), 2u);
  ExpectSamplesInSeqOrder(runs[0], 0, 30);
  ExpectSamplesInSeqOrder(runs[1], 0, 20);
  EXPECT_EQ(runs[1].controller, "casc-lugre");
  EXPECT_DOUBLE_EQ(runs[1].wall_time_s, (2000 * 19 + 1000) * 1e-6);  // its own span only
}

// Run 2's sensors arrive before run 1's last controller states: each stream counts its own runs.
TEST(TraceAssemblerTest, EachStreamCountsItsOwnRuns) {
  std::vector<Event> events;
  for (int k = 0; k < 10; ++k) events.push_back({true, k, "", 0});
  for (int k = 0; k < 5; ++k) events.push_back({false, k, "casc", 0});
  for (int k = 0; k < 8; ++k) events.push_back({true, k, "", 0});  // run 2's sensors
  for (int k = 5; k < 10; ++k) events.push_back({false, k, "casc", 0});
  for (int k = 0; k < 8; ++k) events.push_back({false, k, "pi", 0});
  TraceAssembler assembler("log");
  Feed(assembler, events);
  const std::vector<RunTrace> runs = assembler.Traces();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].controller, "casc");
  ExpectSamplesInSeqOrder(runs[0], 0, 10);
  EXPECT_EQ(runs[1].controller, "pi");
  ExpectSamplesInSeqOrder(runs[1], 0, 8);
  EXPECT_EQ(runs[0].wall_time_s, 0.0);  // no receive times given
}

TEST(TraceAssemblerTest, ControllerTakingOverSplitsTheRun) {
  std::vector<Event> events;
  for (int k = 0; k < 40; ++k) {
    events.push_back({true, k, "", 0});
    if (k < 15) events.push_back({false, k, "casc-lugre", 0});
    // k = 15 .. 24: no controller (the watchdog's time); then pi takes over the same sim run.
    if (k >= 25) events.push_back({false, k, "pi", 0});
  }
  TraceAssembler assembler("lcm");
  Feed(assembler, events);
  const std::vector<RunTrace> runs = assembler.Traces();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].controller, "casc-lugre");
  ExpectSamplesInSeqOrder(runs[0], 0, 15);
  EXPECT_EQ(runs[1].controller, "pi");
  ExpectSamplesInSeqOrder(runs[1], 25, 15);
  EXPECT_EQ(assembler.CountUnpaired(), 10);
}

TEST(TraceAssemblerTest, UnansweredSensorsAreCountedNotSampled) {
  std::vector<Event> events = LockstepRun(10, "casc");
  events.push_back({true, 10, "", 0});       // the run ended before the answer came
  events.push_back({false, 11, "casc", 0});  // an answer to a sensor never seen
  TraceAssembler assembler("lcm");
  Feed(assembler, events);
  const std::vector<RunTrace> runs = assembler.Traces();
  ASSERT_EQ(runs.size(), 1u);
  ExpectSamplesInSeqOrder(runs[0], 0, 10);
  EXPECT_EQ(assembler.CountUnpaired(), 2);
}

TEST(TraceAssemblerTest, SimStatusMarksItsRunsInnerLoop) {
  TraceAssembler assembler("log");
  sim_status_t ideal{};
  ideal.ideal_inner_loop = true;
  sim_status_t real{};
  Feed(assembler, LockstepRun(5, "casc-lugre"));
  assembler.AddSimStatus(ideal);
  Feed(assembler, LockstepRun(5, "casc-lugre"));
  assembler.AddSimStatus(real);
  const std::vector<RunTrace> runs = assembler.Traces();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_TRUE(runs[0].ideal_inner_loop);
  EXPECT_FALSE(runs[1].ideal_inner_loop);
}

TEST(TraceAssemblerTest, NoMessagesNoRuns) {
  TraceAssembler assembler("lcm");
  EXPECT_TRUE(assembler.Traces().empty());
  assembler.AddSensor(Sensor(0));
  EXPECT_TRUE(assembler.Traces().empty());
  EXPECT_EQ(assembler.CountUnpaired(), 1);
}

}  // namespace
}  // namespace nhms
