#pragma once
// What the tests of the LCM loop's two ends over memq:// share: the config, commands as a test
// controller sends them, a fixture with one memq:// transport and the plant, and the trace the
// loop leaves against the in-process one.

#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/control/controller_config.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/experiment/trace_assembler.h"
#include "nhms/nodes/control_node.h"
#include "nhms/plant/plant.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

namespace nhms {

inline const std::string kModel = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";
inline const std::string kConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

inline const ControllerConfig& Config() {
  static const ControllerConfig config = LoadControllerConfig(kConfig);
  return config;
}

using Clock = std::chrono::steady_clock;

// Sessions of a sim and two controllers for the gate's tests (any non-zero ids).
constexpr std::int64_t kGateSim = 0x1111, kCtrlA = 0xaaaa, kCtrlB = 0xbbbb;

inline command_t Command(std::int64_t seq, double u, double p_l = 0,
                         std::int64_t sim_session = kGateSim,
                         std::int64_t controller_session = kCtrlA) {
  command_t c{};
  c.seq = seq;
  c.utime = seq * 5000;
  c.u = u;
  c.p_l_desired = p_l;
  c.controller = "test";
  c.controller_session = controller_session;
  c.sim_session = sim_session;
  return c;
}

// A test controller's answer to a sensor message of a SimNode.
inline command_t Answer(const sensor_t& sensor, double u) {
  return Command(sensor.seq, u, 0, sensor.sim_session);
}

// Sim and controller share one transport, whose handling drives both.
class LoopOverMemq : public ::testing::Test {
 protected:
  LoopOverMemq() : transport_("memq://"), plant_(Plant::FromFile(kModel)) {
    transport_.SetDropFilter({});
  }

  // Collects everything the sim publishes about itself.
  void ListenToStatus() {
    statuses_ = std::make_unique<Subscription<sim_status_t>>(
        transport_, channels_.sim_status,
        [this](const sim_status_t& s) { status_log_.push_back(s); });
  }

  LcmTransport transport_;
  ChannelNames channels_{"TEST_"};
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Subscription<sim_status_t>> statuses_;
  std::vector<sim_status_t> status_log_;
};

// The trace the LCM loop leaves, as nhms-run assembles it.
class TraceListener {
 public:
  TraceListener(LcmTransport& transport, const ChannelNames& channels)
      : sensors_(transport, channels.sensor,
                 [this](const sensor_t& m) { assembler_.AddSensor(m); }),
        states_(transport, channels.controller_state,
                [this](const controller_state_t& m) { assembler_.AddControllerState(m); }) {}
  std::vector<RunTrace> Traces() const { return assembler_.Traces(); }

 private:
  TraceAssembler assembler_{"lcm"};
  Subscription<sensor_t> sensors_;
  Subscription<controller_state_t> states_;
};

inline void ExpectSameTrace(const RunTrace& lcm, const RunTrace& inproc) {
  ASSERT_EQ(lcm.samples.size(), inproc.samples.size());
  for (std::size_t k = 0; k < lcm.samples.size(); ++k) {
    const TraceSample& a = lcm.samples[k];
    const TraceSample& b = inproc.samples[k];
    ASSERT_EQ(a.sensor.t, b.sensor.t) << "k = " << k;
    ASSERT_EQ(a.sensor.y, b.sensor.y) << "k = " << k;
    ASSERT_EQ(a.sensor.v, b.sensor.v) << "k = " << k;
    ASSERT_EQ(a.sensor.p_a, b.sensor.p_a) << "k = " << k;
    ASSERT_EQ(a.sensor.p_b, b.sensor.p_b) << "k = " << k;
    ASSERT_EQ(a.controller.u, b.controller.u) << "k = " << k;
    ASSERT_EQ(a.controller.p_l_desired, b.controller.p_l_desired) << "k = " << k;
    ASSERT_EQ(a.controller.reference.y, b.controller.reference.y) << "k = " << k;
    ASSERT_EQ(a.controller.rho_hat, b.controller.rho_hat) << "k = " << k;
  }
}

inline RunTrace InProcess(const std::string& controller, double duration, bool ideal) {
  const auto plant = Plant::FromFile(kModel);
  const auto node = MakeControlNode(controller, "paper", Config());
  ClosedLoopOptions options;
  options.duration_s = duration;
  options.ideal_inner_loop = ideal;
  return RunClosedLoop(*plant, *node, options);
}

}  // namespace nhms
