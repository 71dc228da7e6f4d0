// The exit-code contract (docs/interfaces.md): every flag, config value, model and CSV is checked
// up front and refused with exit 2 and one line naming what and where; never exit 1, and never the
// top-level handler's "bug:" line, which is only for an exception nothing documented reaches.
// Each case below once ran silently, allocated until bad_alloc, froze the plant or exited 1.
// Outputs, failed writes and input limits: outputs_and_limits_test.cc.
#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/core/program.h"

#include "support/background_program.h"
#include "support/model_text.h"
#include "support/one_line_error.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms::robustness {
namespace {

namespace fs = std::filesystem;
using test::BinPath;
using test::DefaultModelText;
using test::ExpectOneLineError;
using test::ProgramResult;
using test::ReadFile;
using test::Replace;
using test::RunToEnd;
using test::TempDir;

struct RefusedCase {
  std::string program;
  std::vector<std::string> args;
  std::vector<std::string> says;  // fragments of the one line
};

void ExpectRefused(const RefusedCase& c) {
  SCOPED_TRACE(c.program + " " + [&] {
    std::string line;
    for (const std::string& a : c.args) line += a + " ";
    return line;
  }());
  const ProgramResult run = RunToEnd(BinPath(c.program), c.args);
  ExpectOneLineError(run, c.program, 2, c.says);
  EXPECT_EQ(run.err.find(": bug:"), std::string::npos) << run.err;
  EXPECT_EQ(run.out, "");
}

TEST(ExitCodeContract, NhmsRunRefusesDurationsThatCannotRun) {
  const std::vector<std::string> pi = {"--controller", "pi", "--json"};
  for (const char* duration : {"1e9", "inf", "-1", "0", "nan"}) {
    std::vector<std::string> args = pi;
    args.insert(args.end(), {"--duration", duration});
    ExpectRefused({"nhms-run", args, {"--duration"}});
  }
  ExpectRefused({"nhms-run",
                 {"--controller", "pi", "--duration", "1e9"},
                 {"--duration 1e+09", "more than 1000000 control periods", "at most 5000 s"}});
  ExpectRefused({"nhms-run",
                 {"--controller", "pi", "--duration", "0.001"},
                 {"--duration 0.001", "shorter than one control period", "0.005 s"}});
  ExpectRefused({"nhms-run",
                 {"--controller", "pi", "--duration", "nan"},
                 {"must be a finite number of seconds > 0"}});
}

TEST(ExitCodeContract, AControlPeriodOutOfRangeOrOffTheTimestepGridNamesFileAndKey) {
  const TempDir dir;
  const std::string shipped = ReadFile(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
  const std::string line = shipped.substr(
      shipped.find("control_period:"),
      shipped.find('\n', shipped.find("control_period:")) - shipped.find("control_period:"));
  const std::string tiny = dir.Write("tiny.yaml", Replace(shipped, line, "control_period: 1e-9"));
  ExpectRefused({"nhms-run",
                 {"--config", tiny, "--controller", "pi", "--duration", "1"},
                 {tiny, "control_period", ">= 0.0001 and <= 0.1", "1e-09"}});
  // 0.15 ms is in range but 0.6 of the model's 0.25 ms timesteps.
  const std::string off = dir.Write("off.yaml", Replace(shipped, line, "control_period: 0.00015"));
  ExpectRefused({"nhms-run",
                 {"--config", off, "--controller", "pi", "--duration", "1"},
                 {off + ": control_period 0.00015 s", "not a whole number", "timesteps"}});
  ExpectRefused({"nhms-ctrl", {"--config", tiny}, {tiny, "control_period"}});
  // Over LCM the sim checks (nhms-run loads no plant), every run's period before the first run.
  const std::string bs2_line = "  control_period: 0.005       # s, its own";
  ASSERT_NE(shipped.find(bs2_line), std::string::npos);
  const std::string bs2_off = dir.Write(
      "bs2_off.yaml", Replace(shipped, bs2_line, "  control_period: 0.00015     # s, its own"));
  const auto start = std::chrono::steady_clock::now();
  ExpectRefused({"nhms-run",
                 {"--config", bs2_off, "--controller", "pi", "--controller", "bs2", "--duration",
                  "1", "--transport", "lcm", "--lcm-url", "udpm://239.255.76.67:7786?ttl=0"},
                 {bs2_off + ": bs2.control_period 0.00015 s", "not a whole number", "timesteps"}});
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1))
      << "refused before pi's run of 1 s";
}

// The controllers clamp to the config's u_max, the sim's command gate to the model's: a mismatch
// ran in process and failed over LCM after 500 lockstep retries. Now it is refused up front.
TEST(ExitCodeContract, AConfigUMaxThatIsNotTheModelsNamesBothFiles) {
  const TempDir dir;
  const std::string shipped = ReadFile(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
  const std::string line = shipped.substr(
      shipped.find("u_max:"), shipped.find('\n', shipped.find("u_max:")) - shipped.find("u_max:"));
  const std::string wide = dir.Write("wide.yaml", Replace(shipped, line, "u_max: 12"));
  for (const char* transport : {"inproc", "lcm"}) {
    ExpectRefused({"nhms-run",
                   {"--config", wide, "--controller", "pi", "--duration", "1", "--transport",
                    transport, "--lcm-url", "udpm://239.255.76.67:7785?ttl=0"},
                   {wide + ": key 'nominal_hydraulics.u_max' (12 V)", "models/nhms.xml (10 V)"}});
  }
}

TEST(ExitCodeContract, APlotPathThatIsAFileIsRefusedBeforeTheRun) {
  ExpectRefused({"nhms-run",
                 {"--controller", "pi", "--duration", "0.1", "--plot", "/etc/passwd"},
                 {"--plot /etc/passwd", "not a directory"}});
  const TempDir dir;
  const std::string file = dir.Write("file", "");
  ExpectRefused({"nhms-report", {file, "--plot", file}, {"--plot " + file, "not a directory"}});
}

TEST(ExitCodeContract, AModelWithTimestepZeroIsRefused) {
  const TempDir dir;
  const std::string model =
      dir.Write("model.xml", Replace(DefaultModelText(), "timestep=\"2.5e-4\"", "timestep=\"0\""));
  ExpectRefused({"nhms-run",
                 {"--model", model, "--controller", "pi", "--duration", "0.1"},
                 {model, "timestep", "> 0"}});
  const std::string csv = dir.Write("in.csv", "t,u\n0,1\n");
  ExpectRefused({"nhms-sim",
                 {"--model", model, "--open-loop", csv, "--output", dir.Path("o.csv")},
                 {model, "timestep"}});
}

TEST(ExitCodeContract, AnOpenLoopScheduleOutOfBoundsNamesFileAndLineAndWritesNoOutput) {
  const TempDir dir;
  const std::string huge_u = dir.Write("huge_u.csv", "t,u\n0,1\n0.01,1e308\n");
  ExpectRefused({"nhms-sim",
                 {"--open-loop", huge_u, "--output", dir.Path("out1.csv")},
                 {huge_u + ":3", "|u| must be <= 1000 V", "1e308"}});
  EXPECT_FALSE(fs::exists(dir.Path("out1.csv"))) << "a refused schedule leaves no output";
  const std::string late_t = dir.Write("late_t.csv", "t,u\n0,1\n1e9,0\n");
  ExpectRefused({"nhms-sim",
                 {"--open-loop", late_t, "--output", dir.Path("out2.csv")},
                 {late_t + ":3", "t must be <= 3600 s", "1e9"}});
  EXPECT_FALSE(fs::exists(dir.Path("out2.csv")));
  const std::string nan_u = dir.Write("nan_u.csv", "t,u\n0,nan\n");
  ExpectRefused({"nhms-sim",
                 {"--open-loop", nan_u, "--output", dir.Path("out3.csv")},
                 {nan_u + ":2", "finite"}});
  EXPECT_FALSE(fs::exists(dir.Path("out3.csv")));
}

TEST(ExitCodeContract, AnOutputThatIsTheInputIsRefusedAndTheInputKept) {
  const TempDir dir;
  const std::string schedule = "t,u\n0,1\n0.05,-1.5\n";
  const std::string csv = dir.Write("in.csv", schedule);
  fs::create_symlink(csv, dir.Path("link.csv"));
  for (const std::string& output : {csv, dir.Path("./in.csv"), dir.Path("link.csv")}) {
    ExpectRefused({"nhms-sim",
                   {"--open-loop", csv, "--output", output},
                   {"--output " + output, "is the --open-loop file"}});
    EXPECT_EQ(ReadFile(csv), schedule);
  }
}

TEST(ExitCodeContract, TwoProcessesCannotShareMemq) {
  ExpectRefused({"nhms-run",
                 {"--transport", "lcm", "--lcm-url", "memq://", "--controller", "pi"},
                 {"--lcm-url memq://", "two processes", "udpm://"}});
}

TEST(ExitCodeContract, ANumberFlagThatIsNoNumberGetsAShortMessage) {
  for (const char* program : {"nhms-ctrl", "nhms-sim", "nhms-run", "nhms-spy"}) {
    const ProgramResult run = RunToEnd(BinPath(program), {"--duration", "abc"});
    ExpectOneLineError(run, program, 2, {"--duration", "abc"});
    EXPECT_LT(run.err.size(), 120u) << run.err;
  }
  ExpectRefused(
      {"nhms-ctrl", {"--duration", "-1"}, {"--duration must be >= 0 and <= 1e+06 s", "(got -1)"}});
}

TEST(ExitCodeContract, ARealtimePriorityOutsideSchedFifosRangeIsRefused) {
  ExpectRefused({"nhms-sim",
                 {"--lcm-url", "memq://", "--realtime-priority", "100"},
                 {"--realtime-priority 100", "SCHED_FIFO priorities are 1 to 99"}});
  ExpectRefused({"nhms-ctrl",
                 {"--lcm-url", "memq://", "--realtime-priority", "100"},
                 {"--realtime-priority 100", "SCHED_FIFO priorities are 1 to 99"}});
  ExpectRefused({"nhms-ctrl", {"--realtime-priority", "-1"}, {"--realtime-priority must be >= 0"}});
}

// Every number flag has a lower and an upper bound: --realtime-factor 1e-300 made a period's wait
// outlast any SIGTERM, and 1e300 s of --duration is no run.
TEST(ExitCodeContract, EveryFloatFlagHasBothBounds) {
  const std::vector<RefusedCase> cases = {
      {"nhms-sim",
       {"--lcm-url", "memq://", "--realtime-factor", "1e-300"},
       {"--realtime-factor must be >= 0.01 and <= 100", "(got 1e-300)"}},
      {"nhms-sim", {"--lcm-url", "memq://", "--realtime-factor", "1e6"}, {"<= 100"}},
      {"nhms-sim", {"--lcm-url", "memq://", "--rate", "1e9"}, {"--rate must be >= 10"}},
      {"nhms-sim", {"--lcm-url", "memq://", "--period", "1e-9"}, {"--period must be >= 0.0001"}},
      {"nhms-sim", {"--lcm-url", "memq://", "--duration", "1e300"}, {"--duration must be"}},
      {"nhms-ctrl", {"--lcm-url", "memq://", "--duration", "1e300"}, {"<= 1e+06 s"}},
      {"nhms-spy", {"--lcm-url", "memq://", "--duration", "1e300"}, {"--duration must be"}},
      {"nhms-spy", {"--lcm-url", "memq://", "--window", "1e-300"}, {"--window must be >= 0.01"}},
  };
  for (const RefusedCase& c : cases) ExpectRefused(c);
}

// An empty --controller-command ran the built-in controllers without a word.
TEST(ExitCodeContract, AnEmptyControllerCommandIsRefused) {
  ExpectRefused({"nhms-run",
                 {"--transport", "lcm", "--controller-command", ""},
                 {"--controller-command", "is empty"}});
}

// The handler itself: what escapes is named as a bug, with exit 3, never 1.
TEST(ExitCodeContract, AnEscapedExceptionIsABugWithExit3) {
  testing::internal::CaptureStderr();
  const int code = RunProgram("nhms-x", []() -> int { throw std::logic_error("vector::at"); });
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitFault);
  EXPECT_EQ(err, "nhms-x: bug: an exception escaped: vector::at\n");
  testing::internal::CaptureStderr();
  EXPECT_EQ(RunProgram("nhms-x", []() -> int { throw 42; }), kExitFault);
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "nhms-x: bug: an exception of unknown type escaped\n");
}

}  // namespace
}  // namespace nhms::robustness
