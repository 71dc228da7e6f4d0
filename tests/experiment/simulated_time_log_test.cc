// The log of in-process runs (nhms-run --log): every message the two ends publish, each period in
// the order nhms-sim and nhms-ctrl publish it, on a clock of simulation time that runs on from one
// run to the next; read back, it gives the runs' traces.

#include "nhms/experiment/simulated_time_log.h"

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/control/controller_config.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/monitor/log_traces.h"
#include "nhms/nodes/sim_node.h"
#include "nhms/transport/event_log_reader.h"

#include "support/temp_dir.h"

namespace nhms {
namespace {

const std::string kModel = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";
const std::string kConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";

TEST(SimulatedTimeLogTest, LogsEachPeriodAsTheTwoProcessesPublishIt) {
  const test::TempDir dir;
  const std::string path = dir.Path("runs.lcm");
  const auto plant = Plant::FromFile(kModel);
  const ControllerConfig config = LoadControllerConfig(kConfig);
  std::vector<RunTrace> traces;
  {
    EventLogWriter writer(path);
    SimulatedTimeLog log(writer);
    for (const char* controller : {"casc", "pi"}) {
      const auto node = MakeControlNode(controller, "paper", config);
      ClosedLoopOptions options;
      options.duration_s = 0.25;  // 50 periods of 5 ms
      options.on_message = log.Tap();
      traces.push_back(RunClosedLoop(*plant, *node, options));
      log.EndRun();
    }
    writer.Close();
  }
  std::map<std::string, int> per_channel;
  std::vector<std::string> first_period;
  std::int64_t previous = 0;
  ReadEventLog(path, [&](const LoggedEvent& e) {
    ++per_channel[e.channel];
    if (first_period.size() < 6) first_period.push_back(e.channel);
    EXPECT_GE(e.timestamp, previous) << "the log's clock runs forward through both runs";
    previous = e.timestamp;
  });
  EXPECT_EQ(first_period,
            (std::vector<std::string>{"NHMS_SENSOR", "NHMS_PLANT_STATE", "NHMS_SIM_STATUS",
                                      "NHMS_COMMAND", "NHMS_CONTROLLER_STATE", "NHMS_REFERENCE"}));
  for (const char* channel : {"NHMS_SENSOR", "NHMS_PLANT_STATE", "NHMS_COMMAND",
                              "NHMS_CONTROLLER_STATE", "NHMS_REFERENCE"}) {
    EXPECT_EQ(per_channel[channel], 100) << channel;
  }
  const int status_every = SimOptions{}.status_every;
  EXPECT_EQ(per_channel["NHMS_SIM_STATUS"], 2 * (50 / status_every + 1));  // and the final one
  EXPECT_EQ(previous, 2 * 250000);  // the second run's final status 0.25 s after its start

  const LogTraces logged = ReadLogTraces(path, ChannelNames());
  ASSERT_EQ(logged.traces.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(logged.traces[i].controller, traces[i].controller);
    ASSERT_EQ(logged.traces[i].samples.size(), 50u);
    for (std::size_t k = 0; k < 50; ++k) {
      EXPECT_EQ(logged.traces[i].samples[k].sensor.y, traces[i].samples[k].sensor.y);
      EXPECT_EQ(logged.traces[i].samples[k].controller.u, traces[i].samples[k].controller.u);
    }
  }
  EXPECT_EQ(logged.unpaired, 0);
}

}  // namespace
}  // namespace nhms
