// nhms-run --transport lcm --controller-command: a controller process that is not nhms-ctrl, on
// the reference the sim publishes (NHMS_REFERENCE). Ports 7801-7806.

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/control/controller_config.h"

#include "run_figures.h"
#include "support/background_program.h"
#include "support/loopback_route.h"
#include "support/one_line_error.h"
#include "support/read_file.h"

namespace nhms::test {
namespace {

const std::string kSource = NHMS_SOURCE_DIR;

class OutsideControllerTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(MulticastRoutedThroughLoopback()); }
};

std::vector<std::string> PaperOverLcm(int port, const std::string& command) {
  return {"--transport", "lcm",        "--lcm-url", UdpmUrl(port), "--controller-command",
          command,       "--scenario", "paper",     "--json"};
}

// The figure `key` of window `window` of the one run in `json`.
double Figure(const nlohmann::json& json, const std::string& window, const std::string& key) {
  return json["runs"][0]["windows"][window][key].get<double>();
}

// The README's Python PI (examples/python/pi_controller.py) on lcm-gen's Python types, with the
// gains of the C++ pi, against the C++ pi in process.
TEST_F(OutsideControllerTest, PythonPiRunsThePaperScenarioWithinOnePercentOfTheCppPi) {
  const std::string python = NHMS_PYTHON_WITH_LCM;
  const char* ci = std::getenv("CI");
  if (python.empty() && ci != nullptr && std::string(ci) == "true") {
    FAIL() << "CI must have " << kSource << "/.venv with lcm (scripts/setup makes it)";
  }
  if (python.empty()) {
    GTEST_SKIP() << kSource << "/.venv has no python3 that imports lcm: run scripts/setup "
                 << "(CI does) and configure again";
  }
  const ControllerConfig config = LoadControllerConfig(kSource + "/config/controllers.yaml");
  const std::string command = python + " " + kSource + "/examples/python/pi_controller.py --kp " +
                              std::to_string(config.pi.kp) + " --ki " +
                              std::to_string(config.pi.ki);
  const nlohmann::json outside =
      RunJson(PaperOverLcm(7801, command), {"PYTHONPATH=" NHMS_LCM_PYTHON_DIR});
  const nlohmann::json cpp = RunJson({"--controller", "pi", "--scenario", "paper", "--json"});
  ASSERT_EQ(outside["runs"].size(), 1u) << outside;
  EXPECT_EQ(outside["runs"][0]["controller"], "python-pi");
  EXPECT_EQ(outside["runs"][0]["transport"], "lcm");
  EXPECT_EQ(outside["runs"][0]["sim_time_s"].get<double>(), 12.0);
  EXPECT_TRUE(outside["runs"][0]["stable"].get<bool>()) << outside;
  for (const std::string window : {"0-9", "9-11"}) {
    for (const std::string key : {"mpa", "apa"}) {
      const double mine = Figure(outside, window, key);
      const double theirs = Figure(cpp, window, key);
      EXPECT_GT(theirs, 0.0) << window << " " << key;
      EXPECT_NEAR(mine, theirs, 0.01 * theirs) << window << " " << key;
    }
  }
  const double u_max_abs = cpp["runs"][0]["u_max_abs"].get<double>();
  EXPECT_NEAR(outside["runs"][0]["u_max_abs"].get<double>(), u_max_abs, 0.01 * u_max_abs);
}

// Any program: here nhms-ctrl through a shell that reads the prefix from the environment, as an
// outside program would. The sim owns the scenario; the trace is the in-process run's, bit for bit.
TEST_F(OutsideControllerTest, CommandFindsUrlAndPrefixInItsEnvironment) {
  const std::string command = "/bin/sh -c 'exec " + BinPath("nhms-ctrl") +
                              " --controller pi --channel-prefix \"$NHMS_CHANNEL_PREFIX\"'";
  const nlohmann::json outside = RunJson(PaperOverLcm(7802, command));
  const nlohmann::json inproc = RunJson({"--controller", "pi", "--scenario", "paper", "--json"});
  ExpectSameFigures(outside, inproc, 1);
}

TEST_F(OutsideControllerTest, ControllerNameNamesTheRun) {
  const std::string command = "/bin/sh -c 'exec " + BinPath("nhms-ctrl") +
                              " --controller pi --channel-prefix \"$NHMS_CHANNEL_PREFIX\"'";
  std::vector<std::string> args = PaperOverLcm(7803, command);
  args.insert(args.end(), {"--controller-name", "my-pi", "--duration", "0.5"});
  const nlohmann::json json = RunJson(args);
  EXPECT_EQ(json["runs"][0]["controller"], "my-pi") << json;
}

TEST_F(OutsideControllerTest, BadCommandLinesAreRefusedBeforeAnythingStarts) {
  ExpectOneLineError(RunToEnd(BinPath("nhms-run"), PaperOverLcm(7804, "  ")), "nhms-run", 2,
                     {"--controller-command", "no program"});
  ExpectOneLineError(RunToEnd(BinPath("nhms-run"), PaperOverLcm(7804, "python3 'x.py")), "nhms-run",
                     2, {"--controller-command", "' is not closed"});
  ExpectOneLineError(RunToEnd(BinPath("nhms-run"), {"--controller-command", "true"}), "nhms-run", 2,
                     {"--controller-command", "--transport lcm"});
  std::vector<std::string> both = PaperOverLcm(7804, "true");
  both.insert(both.end(), {"--controller", "pi"});
  ExpectOneLineError(RunToEnd(BinPath("nhms-run"), both), "nhms-run", 2,
                     {"--controller-command", "no --controller"});
}

TEST_F(OutsideControllerTest, ACommandThatCannotStartOrDiesIsARunTimeFault) {
  ExpectOneLineError(RunToEnd(BinPath("nhms-run"), PaperOverLcm(7805, "/no/such/controller")),
                     "nhms-run", 3, {"cannot start", "/no/such/controller"});
  ExpectOneLineError(RunToEnd(BinPath("nhms-run"), PaperOverLcm(7805, "no-such-controller-xyz")),
                     "nhms-run", 3, {"cannot start", "no-such-controller-xyz", "PATH"});
  const ProgramResult died =
      RunToEnd(BinPath("nhms-run"), PaperOverLcm(7806, "/bin/sh -c 'exit 4'"));
  EXPECT_EQ(died.exit_code(), 3) << Describe(died);
  EXPECT_NE(died.err.find("the controller command (/bin/sh) died: exit code 4"), std::string::npos)
      << died.err;
  EXPECT_LT(died.wall_s, 5.0) << "noticed at once, not after the sim's lockstep timeout";
}

}  // namespace
}  // namespace nhms::test
