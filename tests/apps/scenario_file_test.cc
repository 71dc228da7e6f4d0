// Scenarios and figure-of-merit windows through the real programs: config/scenarios/steps.csv
// over LCM in lockstep giving the in-process run bit for bit and settling every step, malformed
// files and windows refused with exit 2, setpoints beyond the stroke refused by nhms-ctrl, and a
// controller gone non-finite stopping the run with exit 3.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>

#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

#include "support/background_program.h"
#include "support/loopback_route.h"
#include "support/model_text.h"
#include "support/one_line_error.h"
#include "support/read_file.h"
#include "support/rig_priority.h"
#include "support/shell_setpoints.h"
#include "support/steps_scenario.h"
#include "support/temp_dir.h"

namespace nhms {
namespace {

using test::AtRigPriority;
using test::BackgroundProgram;
using test::BinPath;
using test::ExpectOneLineError;
using test::ProgramResult;
using test::RunToEnd;
using test::ShellSetpoints;
using test::TempDir;
using test::UdpmUrl;

const std::string kSteps = std::string(NHMS_SOURCE_DIR) + "/config/scenarios/steps.csv";
const std::string kConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";

using test::kStepTargets;
using test::kStepTimes;

class ScenarioFileTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(test::MulticastRoutedThroughLoopback()); }
};

ProgramResult RunNhmsRun(const std::vector<std::string>& args) {
  return RunToEnd(BinPath("nhms-run"), args, {}, std::chrono::seconds(120));
}

// The trace CSV's rows, transport column blanked: the in-process and LCM runs compare equal.
struct TraceRows {
  std::vector<std::string> rows;
  std::vector<double> t, y;
};

TraceRows ReadTrace(const std::string& path) {
  std::istringstream in(test::ReadFile(path));
  std::string line;
  std::getline(in, line);  // header: controller,transport,ideal_inner_loop,t,y_r,dy_r,ddy_r,y,...
  TraceRows trace;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    trace.t.push_back(std::stod(cells.at(3)));
    trace.y.push_back(std::stod(cells.at(7)));
    cells[1].clear();
    std::string joined;
    for (const std::string& c : cells) joined += c + ",";
    trace.rows.push_back(joined);
  }
  return trace;
}

TEST_F(ScenarioFileTest, StepsOverLcmGiveTheInProcessRunAndSettleEveryStep) {
  const TempDir dir;
  for (const std::string controller : {"casc-lugre", "casc", "pi"}) {
    SCOPED_TRACE(controller);
    const std::vector<std::string> common = {"--scenario", kSteps, "--controller", controller,
                                             "--json"};
    std::vector<std::string> lcm_args = common, inproc_args = common;
    lcm_args.insert(lcm_args.end(), {"--transport", "lcm", "--lcm-url", UdpmUrl(7650), "--csv",
                                     dir.Path(controller + "-lcm.csv")});
    inproc_args.insert(inproc_args.end(), {"--csv", dir.Path(controller + "-inproc.csv")});
    const ProgramResult lcm = RunNhmsRun(lcm_args);
    const ProgramResult inproc = RunNhmsRun(inproc_args);
    ASSERT_TRUE(lcm.status.ok()) << lcm.status.Describe() << ": " << lcm.err;
    ASSERT_TRUE(inproc.status.ok()) << inproc.status.Describe() << ": " << inproc.err;

    nlohmann::json a = nlohmann::json::parse(lcm.out)["runs"][0];
    nlohmann::json b = nlohmann::json::parse(inproc.out)["runs"][0];
    EXPECT_EQ(nlohmann::json::parse(lcm.out)["scenario"], kSteps);
    ASSERT_TRUE(a["windows"].contains("0-10")) << a;  // one window over the whole run
    EXPECT_EQ(a["windows"], b["windows"]);
    EXPECT_EQ(a["stable"], b["stable"]);
    EXPECT_EQ(a["sim_time_s"].get<double>(), 10.0);
    EXPECT_TRUE(a["stable"].get<bool>()) << a;

    const TraceRows over_lcm = ReadTrace(dir.Path(controller + "-lcm.csv"));
    const TraceRows in_process = ReadTrace(dir.Path(controller + "-inproc.csv"));
    ASSERT_EQ(over_lcm.rows.size(), 2000u);
    EXPECT_EQ(over_lcm.rows, in_process.rows) << "lockstep over LCM is the in-process run";
    for (std::size_t i = 0; i + 1 < std::size(kStepTimes); ++i) {
      double worst = 0;
      for (std::size_t k = 0; k < over_lcm.t.size(); ++k) {
        if (over_lcm.t[k] < kStepTimes[i] + 1 - 1e-9 || over_lcm.t[k] >= kStepTimes[i + 1] - 1e-9) {
          continue;
        }
        worst = std::max(worst, std::fabs(over_lcm.y[k] - kStepTargets[i]));
      }
      EXPECT_LE(worst, test::SettledWithin(controller))
          << controller << ": max |y - r| over [" << kStepTimes[i] + 1 << ", " << kStepTimes[i + 1]
          << ") s";
    }
  }
}

TEST_F(ScenarioFileTest, WindowsAreTakenAsGivenWithinTheRunAndOneBeyondItIsRefused) {
  const ProgramResult r =
      RunNhmsRun({"--controller", "pi", "--duration", "2", "--windows", "0-1,1-2", "--json"});
  ASSERT_TRUE(r.status.ok()) << r.err;
  const nlohmann::json run = nlohmann::json::parse(r.out)["runs"][0];
  EXPECT_GT(run["windows"]["0-1"]["mpa"].get<double>(), 0.0);
  EXPECT_GT(run["windows"]["1-2"]["mpa"].get<double>(), 0.0);
  EXPECT_EQ(run["span_s"], nlohmann::json::array({0.0, 2.0}));
  EXPECT_EQ(run["covered_s"]["1-2"], nlohmann::json::array({1.0, 2.0}));
  // Known before the run: a window beyond its end is refused, naming what the run covers.
  ExpectOneLineError(RunNhmsRun({"--controller", "pi", "--duration", "2", "--windows", "0-1,9-11"}),
                     "nhms-run", 2,
                     {"--windows: window '9-11' reaches beyond the run, which covers 0-2 s"});
  ExpectOneLineError(RunNhmsRun({"--controller", "pi", "--windows", "0-20"}), "nhms-run", 2,
                     {"--windows: window '0-20' reaches beyond the run, which covers 0-12 s"});
}

TEST_F(ScenarioFileTest, ARunShorterThanThePapersWindowsIsTakenOverItsWholeSpan) {
  // --duration 1 on paper: 0-9 and 9-11 lie beyond it, so the one window is 0-1, labelled so.
  const ProgramResult r = RunNhmsRun({"--controller", "pi", "--duration", "1", "--json"});
  ASSERT_TRUE(r.status.ok()) << r.err;
  const nlohmann::json run = nlohmann::json::parse(r.out)["runs"][0];
  ASSERT_EQ(run["windows"].size(), 1u) << run.dump();
  EXPECT_GT(run["windows"]["0-1"]["mpa"].get<double>(), 0.0) << run.dump();
  const ProgramResult table = RunNhmsRun({"--controller", "pi", "--duration", "1"});
  ASSERT_TRUE(table.status.ok()) << table.err;
  EXPECT_EQ(table.out.find("0-9"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find(" 0-1       0-1 "), std::string::npos) << table.out;
}

TEST_F(ScenarioFileTest, TheReportTakesWindowsToo) {
  const TempDir dir;
  const ProgramResult run = RunNhmsRun({"--controller", "pi", "--duration", "3", "--scenario",
                                        kSteps, "--log", dir.Path("steps.lcmlog")});
  ASSERT_TRUE(run.status.ok()) << run.err;
  const ProgramResult report = RunToEnd(
      BinPath("nhms-report"), {dir.Path("steps.lcmlog"), "--windows", "0-3,5-6", "--json"});
  ASSERT_TRUE(report.status.ok()) << report.err;
  const nlohmann::json windows = nlohmann::json::parse(report.out)["runs"][0]["windows"];
  EXPECT_GT(windows["0-3"]["mpa"].get<double>(), 0.0) << windows;
  EXPECT_TRUE(windows["5-6"].is_null()) << windows;
  ExpectOneLineError(
      RunToEnd(BinPath("nhms-report"), {dir.Path("steps.lcmlog"), "--windows", "2-1"}),
      "nhms-report", 2, {"--windows"});
}

TEST_F(ScenarioFileTest, MalformedWindowsAreRefused) {
  for (const std::string bad :
       {"", "0-9,", "9", "a-b", "9-0", "0-9,0-9", "-1-2", "0-inf", "0-nan"}) {
    SCOPED_TRACE(bad);
    ExpectOneLineError(RunNhmsRun({"--controller", "pi", "--windows", bad}), "nhms-run", 2,
                       {"--windows"});
  }
}

struct BadFile {
  std::string text;
  int line;
  std::string says;
};

TEST_F(ScenarioFileTest, MalformedScenarioFilesAreRefusedNamingFileAndLine) {
  const TempDir dir;
  const BadFile bad_files[] = {
      {"", 0, "empty file"},
      {"time,r\n0,0\n1,0\n", 1, "header"},
      {"t,r,u\n0,0\n1,0\n", 1, "header"},
      {"t,r\n0,0\n", 2, "at least two rows"},
      {"t,r\n0.5,0\n1,0\n", 2, "t = 0"},
      {"t,r\n0,0\n1,abc\n2,0\n", 3, "two finite numbers"},
      {"t,r\n0,0\n1,nan\n2,0\n", 3, "two finite numbers"},
      {"t,r\n0,0\ninf,0\n", 3, "two finite numbers"},
      {"t,r\n0,0\n1,1e999\n2,0\n", 3, "two finite numbers"},
      {"t,r\n0,0\n1,0,0\n2,0\n", 3, "two finite numbers"},
      {"t,r\n0,0\n\n2,0\n", 3, "two finite numbers"},
      {"t,r\n0,0\n2,0.01\n1,0\n", 4, "increase"},
      {"t,r\n0,0\n2,0.01\n2,0\n", 4, "increase"},
      {"t,r\n0,0\n2,0.01\n2.001,0\n", 4, "one control period"},
  };
  int index = 0;
  for (const BadFile& bad : bad_files) {
    const std::string path = dir.Write("bad" + std::to_string(index++) + ".csv", bad.text);
    SCOPED_TRACE(path + ": " + bad.text);
    const std::string where = path + ":" + std::to_string(bad.line) + ": ";
    ExpectOneLineError(RunNhmsRun({"--controller", "pi", "--scenario", path}), "nhms-run", 2,
                       {where, bad.says});
    ExpectOneLineError(RunToEnd(BinPath("nhms-ctrl"), {"--scenario", path}), "nhms-ctrl", 2,
                       {where, bad.says});
  }
  ExpectOneLineError(RunNhmsRun({"--scenario", dir.Path("missing.csv")}), "nhms-run", 2,
                     {"missing.csv", "cannot open"});
  // One control period after the row before is enough: the last row ends the run there.
  const ProgramResult shortest =
      RunNhmsRun({"--controller", "pi", "--json", "--scenario",
                  dir.Write("shortest.csv", "t,r\r\n0,0\r\n0.995,0.001\r\n1,0\r\n")});
  ASSERT_TRUE(shortest.status.ok()) << shortest.err;
  EXPECT_EQ(nlohmann::json::parse(shortest.out)["runs"][0]["sim_time_s"].get<double>(), 1.0);
}

// From a shell: 5 mm, then 100 mm (beyond the 48 mm the stroke allows) and 1e300 mm (finite, so
// nhms-setpoint sends it): nhms-ctrl refuses both, counts them, and the load stays at 5 mm.
// nhms-setpoint says so: exit 0 for the one taken, 2 with the reason and the range for the rest.
TEST_F(ScenarioFileTest, SetpointsBeyondTheStrokeAreRefusedByTheController) {
  const std::string url = UdpmUrl(7652);
  const ChannelNames channels;
  LcmTransport transport(url);
  Subscription<plant_state_t> plant(transport, channels.plant_state);
  Subscription<controller_state_t> state(transport, channels.controller_state);
  const Subscription<setpoint_t> setpoints(transport, channels.setpoint);
  BackgroundProgram ctrl(BinPath("nhms-ctrl"),
                         AtRigPriority({"--scenario", "setpoint", "--lcm-url", url}));
  BackgroundProgram sim(BinPath("nhms-sim"),
                        AtRigPriority({"--mode", "realtime", "--realtime-factor", "4", "--duration",
                                       "60", "--lcm-url", url}));
  ShellSetpoints shell(url, {{{"5"}, 1.0}, {{"100", "1e300"}, 1.5, 2}}, 0.5);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!sim.Exited() && std::chrono::steady_clock::now() < deadline) {
    transport.HandleFor(std::chrono::milliseconds(10));
    if (plant.has_message() && shell.Advance(plant.latest().t, setpoints.received_count())) {
      sim.Signal(SIGTERM);
      break;
    }
  }
  EXPECT_TRUE(sim.Wait(std::chrono::seconds(5)).status.ok());
  transport.HandleFor(std::chrono::milliseconds(100));
  ASSERT_EQ(shell.steps_seen(), 2u);
  ASSERT_TRUE(state.has_message());
  EXPECT_EQ(state.latest().setpoints_refused, 2);
  EXPECT_GE(plant.latest().t, shell.seen_at(1) + 1.5);
  EXPECT_NEAR(plant.latest().y, 5e-3, 0.2e-3) << "the load stayed at the last valid target";
  ASSERT_EQ(shell.said().size(), 3u);
  EXPECT_EQ(shell.said()[0],
            "nhms-setpoint: 5 mm (0.005 m; a bare number is millimetres) taken "
            "by nhms-ctrl casc-lugre\n");
  EXPECT_EQ(shell.said()[1],
            "nhms-setpoint: 100 mm (0.1 m; a bare number is millimetres) "
            "refused by nhms-ctrl casc-lugre: beyond the stroke less its margin; "
            "it takes -48 mm to 48 mm (|position| <= 0.048 m)\n");
  EXPECT_NE(shell.said()[2].find("refused by nhms-ctrl casc-lugre: beyond the stroke"),
            std::string::npos)
      << shell.said()[2];
  const ProgramResult c = ctrl.Wait(std::chrono::seconds(5));
  EXPECT_TRUE(c.status.ok()) << c.err;
  // On exit it says what it refused, and why.
  EXPECT_NE(c.err.find("nhms-ctrl: refused 2 setpoint(s) beyond the stroke less its margin "
                       "(|position| <= 0.048 m), 0 not finite and 0 that did not decode"),
            std::string::npos)
      << c.err;
}

TEST_F(ScenarioFileTest, NhmsRunRefusesASetpointStrokeBeyondTheModels) {
  const TempDir dir;
  const std::string model = dir.Write(
      "short.xml",
      test::Replace(test::DefaultModelText(), "range=\"-0.05 0.05\"", "range=\"-0.03 0.03\""));
  ExpectOneLineError(RunNhmsRun({"--scenario", "setpoint", "--duration", "1", "--controller", "pi",
                                 "--model", model}),
                     "nhms-run", 2, {"setpoint.stroke", "short.xml"});
  EXPECT_TRUE(RunNhmsRun({"--duration", "1", "--controller", "pi", "--model", model}).status.ok())
      << "the paper scenario has no setpoints to check";
}

// docs/control.md: a non-finite controller state is a fault (tested on the node in nodes_test and
// control_node_test). No config reaches it: with adaptation gains of 1e300 and boxes as wide
// as a double the projection and the pauses at saturation and at the end stop keep every
// estimate finite, and the run ends with an honest "stable": false.
TEST_F(ScenarioFileTest, AbsurdAdaptationGainsStayFiniteAndAreReportedUnstable) {
  const TempDir dir;
  std::string config = test::ReadFile(kConfig);
  for (const auto& [pattern, replacement] :
       {std::pair<std::string, std::string>{R"(theta: \[[^\]]*\])", "theta: [1e300, 1e300]"},
        {R"(theta_stiffness: \[[^\]]*\])", "theta_stiffness: [1e-300, 1e308]"},
        {R"(theta_damping: \[[^\]]*\])", "theta_damping: [1e-300, 1e308]"}}) {
    const std::string edited = std::regex_replace(config, std::regex(pattern), replacement);
    ASSERT_NE(edited, config) << pattern;
    config = edited;
  }
  const std::string path = dir.Write("overflowing.yaml", config);

  const ProgramResult run = RunNhmsRun({"--controller", "casc", "--config", path, "--json"});
  ASSERT_TRUE(run.status.ok()) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_FALSE(json["runs"][0]["stable"].get<bool>());
  EXPECT_GT(json["runs"][0]["saturated_share"].get<double>(), 0.5);
}

}  // namespace
}  // namespace nhms
