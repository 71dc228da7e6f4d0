// Issue 20, items 2-5: what a careless user can do to the programs' files. An output named as one
// of the inputs (by any path: a link, "./x", a hard link) is refused before anything is written,
// a failed write is a fault naming the output and leaves the file that was there, and an input
// that never ends, a directory or a number out of range is refused in one line. Every case checks
// that each input is byte for byte what it was.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "nhms/core/line_budget.h"
#include "nhms/process/child_process.h"
#include "nhms/transport/event_log_reader.h"
#include "nhms/transport/event_log_writer.h"
#include "nhms/transport/messages.h"

#include "support/background_program.h"
#include "support/loopback_route.h"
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

const std::string kConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";

// The bytes of each file, to compare after a run.
std::map<std::string, std::string> Snapshot(const std::vector<std::string>& paths) {
  std::map<std::string, std::string> bytes;
  for (const std::string& path : paths) bytes[path] = ReadFile(path);
  return bytes;
}

void ExpectUnchanged(const std::map<std::string, std::string>& before) {
  for (const auto& [path, bytes] : before) {
    EXPECT_EQ(ReadFile(path), bytes) << path << " changed";
  }
}

// No temporary file (".NAME.XXXXXX") left beside the outputs.
void ExpectNoTemporaryFiles(const std::string& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    EXPECT_NE(name.front(), '.') << "left behind: " << name;
  }
}

ProgramResult RunBin(const std::string& program, const std::vector<std::string>& args) {
  return RunToEnd(BinPath(program), args);
}

// `program args` with stdout on `stdout_path` (through /bin/sh, which only redirects), and with
// `file_blocks` (512 B each) as the largest file it may write when > 0 (SIGXFSZ ignored, so a
// write past it fails with EFBIG as on a full disk).
ProgramResult RunRedirected(const std::string& program, const std::vector<std::string>& args,
                            const std::string& stdout_path, int file_blocks = 0) {
  std::string script = "trap '' XFSZ; ";
  if (file_blocks > 0) script += "ulimit -f " + std::to_string(file_blocks) + "; ";
  script += "exec \"$0\" \"$@\" > " + stdout_path;
  std::vector<std::string> sh_args = {"-c", script, BinPath(program)};
  sh_args.insert(sh_args.end(), args.begin(), args.end());
  return RunToEnd("/bin/sh", sh_args);
}

void ExpectRefused(const ProgramResult& run, const std::string& program,
                   const std::vector<std::string>& says) {
  ExpectOneLineError(run, program, 2, says);
  EXPECT_EQ(run.err.find(": bug:"), std::string::npos) << run.err;
}

TEST(OutputsNeverOverwriteInputs, EveryProgramRefusesAnOutputThatIsAnInputByAnyPath) {
  const TempDir dir;
  const std::string model = dir.Write("model.xml", DefaultModelText());
  const std::string config = dir.Write("config.yaml", ReadFile(kConfig));
  const std::string scenario = dir.Write("steps.csv", "t,r\n0,0\n0.05,0.001\n0.1,0\n");
  const std::string log = dir.Write("run.lcm", "not a log, but precious\n");
  const std::string spec = dir.Write("sweep.yaml", "controllers: [pi]\nduration: 0.05\n");
  const std::string schedule = dir.Write("u.csv", "t,u\n0,1\n0.05,-1\n");
  fs::create_symlink(log, dir.Path("link.lcm"));
  fs::create_hard_link(config, dir.Path("hard.yaml"));
  const auto before = Snapshot({model, config, scenario, log, spec, schedule});
  const std::vector<std::string> run = {"--model",    model,    "--config",     config,
                                        "--scenario", scenario, "--controller", "pi"};
  const auto with = [](std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  struct Case {
    std::string program;
    std::vector<std::string> args;
    std::vector<std::string> says;
  };
  const std::vector<Case> cases = {
      {"nhms-report", {log, "--csv", log}, {"--csv " + log, "is the LOG file"}},
      {"nhms-report", {log, "--csv", dir.Path("./run.lcm")}, {"is the LOG file"}},
      {"nhms-report", {log, "--csv", dir.Path("link.lcm")}, {"is the LOG file"}},
      {"nhms-report", {dir.Path("link.lcm"), "--csv", log}, {"is the LOG file"}},
      {"nhms-run", with(run, {"--csv", model}), {"--csv " + model, "is the --model file"}},
      {"nhms-run", with(run, {"--log", config}), {"--log " + config, "is the --config file"}},
      {"nhms-run", with(run, {"--log", dir.Path("hard.yaml")}), {"is the --config file"}},
      {"nhms-run", with(run, {"--csv", scenario}), {"is the --scenario file"}},
      {"nhms-run",
       with(run, {"--log", dir.Path("o.lcm"), "--csv", dir.Path("./o.lcm")}),
       {"is also the --log output"}},
      {"nhms-sweep", {spec, "--csv", spec}, {"--csv " + spec, "is the spec file"}},
      {"nhms-sweep", {spec, "--jsonl", spec}, {"is the spec file"}},
      {"nhms-sim",
       {"--model", model, "--open-loop", schedule, "--output", model},
       {"--output " + model, "is the --model file"}},
      {"nhms-inner-loop", {"--config", config, "--bode-csv", config}, {"is the --config file"}},
      {"nhms-run", with(run, {"--csv", "/dev/null"}), {"--csv /dev/null", "not a regular file"}},
      {"nhms-run", with(run, {"--csv", dir.Path("no/such/out.csv")}), {"does not exist"}},
      {"nhms-run", with(run, {"--csv", dir.Path(".")}), {"is a directory"}},
  };
  for (const Case& c : cases) {
    std::string line = c.program;
    for (const std::string& a : c.args) line += " " + a;
    SCOPED_TRACE(line);
    const auto start = std::chrono::steady_clock::now();
    ExpectRefused(RunBin(c.program, c.args), c.program, c.says);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5))
        << "refused before any run";
    ExpectUnchanged(before);
  }
  EXPECT_FALSE(fs::exists(dir.Path("o.lcm")));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(OutputsNeverOverwriteInputs, APlotFolderHoldingTheScenarioAsTraceCsvIsRefused) {
  const TempDir dir;
  const std::string scenario = dir.Write("trace.csv", "t,r\n0,0\n0.1,0\n");
  const auto before = Snapshot({scenario});
  ExpectRefused(
      RunBin("nhms-run", {"--scenario", scenario, "--controller", "pi", "--plot", dir.Path(".")}),
      "nhms-run", {"--plot", "trace.csv is the --scenario file"});
  ExpectUnchanged(before);
}

TEST(WriteFailuresAreFaults, StdoutThatCannotBeWrittenExits3NamingIt) {
  const TempDir dir;
  ExpectOneLineError(
      RunRedirected("nhms-run", {"--controller", "pi", "--duration", "0.05", "--json"},
                    "/dev/full"),
      "nhms-run", 3, {"stdout: writing the output failed", "No space left"});
  ExpectOneLineError(
      RunRedirected("nhms-run", {"--controller", "pi", "--duration", "0.05"}, "/dev/full"),
      "nhms-run", 3, {"stdout: writing the output failed"});
  // A log for nhms-report, written by nhms-run.
  const std::string log = dir.Path("run.lcm");
  ASSERT_EQ(
      RunBin("nhms-run", {"--controller", "pi", "--duration", "0.05", "--log", log}).exit_code(),
      0);
  const auto before = Snapshot({log});
  for (const bool json : {true, false}) {
    std::vector<std::string> args = {log, "--windows", "0-0.05"};
    if (json) args.push_back("--json");
    ExpectOneLineError(RunRedirected("nhms-report", args, "/dev/full"), "nhms-report", 3,
                       {"stdout: writing the output failed"});
  }
  const std::string spec = dir.Write("sweep.yaml", "controllers: [pi]\nduration: 0.05\n");
  ExpectOneLineError(RunRedirected("nhms-sweep", {spec, "--jobs", "1"}, "/dev/full"), "nhms-sweep",
                     3, {"stdout: writing the output failed"});
  ExpectUnchanged(before);
  // The same runs to a writable stdout succeed: the test can fail.
  EXPECT_EQ(
      RunRedirected("nhms-report", {log, "--windows", "0-0.05", "--json"}, dir.Path("report.json"))
          .exit_code(),
      0);
  EXPECT_NE(ReadFile(dir.Path("report.json")).find("\"runs\""), std::string::npos);
}

// A file too large for the file system (here RLIMIT_FSIZE, as a full disk: the write fails) is a
// fault naming it, and the file that was at the path stays as it was.
TEST(WriteFailuresAreFaults, AFailedFileWriteExits3AndKeepsTheOldFile) {
  const TempDir dir;
  const std::string previous = "the previous run's trace, kept\n";
  struct Case {
    std::string program;
    std::vector<std::string> args;
    std::string output;
  };
  const std::string spec = dir.Write(  // 6 rows of 450 B
      "sweep.yaml",
      "controllers: [pi, casc]\nduration: 0.05\ngrid:\n  mass: {factor: [0.9, 1, 1.1]}\n");
  const std::vector<Case> cases = {
      {"nhms-run",
       {"--controller", "pi", "--duration", "0.5", "--csv", dir.Path("t.csv")},
       dir.Path("t.csv")},
      {"nhms-run",
       {"--controller", "pi", "--duration", "0.5", "--log", dir.Path("t.lcm")},
       dir.Path("t.lcm")},
      {"nhms-sweep", {spec, "--jobs", "1", "--jsonl", dir.Path("s.jsonl")}, dir.Path("s.jsonl")},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.program + " " + c.output);
    dir.Write(fs::path(c.output).filename().string(), previous);
    const ProgramResult run = RunRedirected(c.program, c.args, "/dev/null", 2);  // 1 KiB
    ExpectOneLineError(run, c.program, 3, {c.output, "writing", "failed", "File too large"});
    EXPECT_EQ(ReadFile(c.output), previous);
    ExpectNoTemporaryFiles(dir.Path("."));
  }
  // Without the limit the same run writes its output.
  ASSERT_EQ(RunRedirected("nhms-run", cases[0].args, "/dev/null").exit_code(), 0);
  EXPECT_EQ(ReadFile(cases[0].output).rfind("controller,", 0), 0u);
}

TEST(BoundedInputs, AFileThatNeverEndsOrADirectoryIsRefusedQuicklyNamingTheLimit) {
  const TempDir dir;
  fs::create_symlink("/dev/zero", dir.Path("zero.csv"));
  fs::create_symlink("/dev/zero", dir.Path("zero.yaml"));
  fs::create_symlink("/dev/zero", dir.Path("zero.xml"));
  fs::create_directory(dir.Path("folder.csv"));
  fs::create_directory(dir.Path("folder.yaml"));
  const std::string out = dir.Path("out.csv");
  struct Case {
    std::string program;
    std::vector<std::string> args;
    std::vector<std::string> says;
  };
  const std::vector<Case> cases = {
      {"nhms-run",
       {"--scenario", dir.Path("zero.csv"), "--controller", "pi"},
       {dir.Path("zero.csv"), "more than 64 MiB", "scenario CSV"}},
      {"nhms-run",
       {"--config", dir.Path("zero.yaml"), "--controller", "pi"},
       {dir.Path("zero.yaml"), "more than 1 MiB", "controller config"}},
      {"nhms-run",
       {"--model", dir.Path("zero.xml"), "--controller", "pi", "--duration", "0.1"},
       {dir.Path("zero.xml"), "not a regular file"}},
      {"nhms-sim",
       {"--open-loop", dir.Path("zero.csv"), "--output", out},
       {dir.Path("zero.csv"), "more than 64 MiB", "voltage schedule"}},
      {"nhms-sweep", {dir.Path("zero.yaml")}, {"more than 1 MiB", "sweep spec"}},
      {"nhms-report", {dir.Path("zero.csv")}, {"not a regular file", "LCM event log"}},
      {"nhms-run",
       {"--scenario", dir.Path("folder.csv"), "--controller", "pi"},
       {dir.Path("folder.csv") + ": is a directory"}},
      {"nhms-run",
       {"--config", dir.Path("folder.yaml"), "--controller", "pi"},
       {dir.Path("folder.yaml") + ": is a directory"}},
      {"nhms-sim", {"--open-loop", dir.Path("folder.csv"), "--output", out}, {"is a directory"}},
      {"nhms-report", {dir.Path(".")}, {"is a directory"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.program + " " + c.args.front());
    const ProgramResult run = RunBin(c.program, c.args);
    ExpectRefused(run, c.program, c.says);
    EXPECT_LT(run.wall_s, 5.0);
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(BoundedInputs, SweepGridsAreBoundedLikeRandomDraws) {
  const TempDir dir;
  std::string grid = "controllers: [pi]\ngrid:\n";
  for (const char* p : {"mass", "bulk_modulus", "supply_pressure", "viscous_friction", "area"}) {
    grid += std::string("  ") + p + ": {factor: [";
    for (int i = 0; i < 100; ++i) grid += (i ? ", " : "") + std::to_string(0.5 + i * 0.01);
    grid += "]}\n";
  }
  const std::string spec = dir.Write("huge.yaml", grid);
  const ProgramResult run = RunBin("nhms-sweep", {spec});
  ExpectRefused(run, "nhms-sweep", {spec, "1e+10 runs", "more than the limit of 1000000"});
  EXPECT_LT(run.wall_s, 5.0);
}

TEST(BoundedInputs, ATimestepOrARunTooFineToStepIsRefusedWithTheEstimate) {
  const TempDir dir;
  const std::string fine = dir.Write(
      "fine.xml", Replace(DefaultModelText(), "timestep=\"2.5e-4\"", "timestep=\"1e-12\""));
  ExpectRefused(RunBin("nhms-sim", {"--check", "--model", fine}), "nhms-sim",
                {fine, "timestep 1e-12 s", ">= 1e-06 s and <= 1 s", "1e+12 MuJoCo steps"});
  // 4 us steps are allowed, but 5000 s of them are more than 10^9 steps.
  const std::string small = dir.Write(
      "small.xml", Replace(DefaultModelText(), "timestep=\"2.5e-4\"", "timestep=\"4e-6\""));
  ExpectRefused(RunBin("nhms-run", {"--model", small, "--controller", "pi", "--duration", "5000"}),
                "nhms-run", {"--duration 5000 s", "1.25e+09 MuJoCo steps", "more than 1e+09"});
  ExpectRefused(
      RunBin("nhms-sim", {"--model", small, "--lcm-url", "memq://", "--duration", "6000"}),
      "nhms-sim", {"--duration 6000 s", "1.5e+09 MuJoCo steps"});
}

TEST(BoundedInputs, SensorNoiseBeyondTheScaleOfWhatItMeasuresIsRefused) {
  const TempDir dir;
  for (const auto& [name, value, says] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"sensor_position_std", "1e308", "the stroke"},
           {"sensor_pressure_std", "1e12", "the supply pressure"},
           {"sensor_velocity_quantum", "1e6", "the stroke per 10 ms"}}) {
    const std::string model =
        dir.Write(name + ".xml", test::WithNumeric(DefaultModelText(), name, value));
    const ProgramResult run =
        RunBin("nhms-run", {"--model", model, "--controller", "pi", "--duration", "0.1"});
    ExpectRefused(run, "nhms-run", {model, name, says});
    EXPECT_LT(run.wall_s, 5.0);
  }
}

TEST(BoundedInputs, AScenarioTargetBeyondTheStrokeOrNotDecimalIsRefused) {
  ASSERT_TRUE(test::MulticastRoutedThroughLoopback());  // refused before, but named a udpm URL
  const TempDir dir;
  for (const auto& [r, says] : std::vector<std::pair<std::string, std::string>>{
           {"1", "|r| must be <= 0.048 m"},
           {"1e300", "|r| must be <= 0.048 m"},
           {"0x10", "two finite numbers (decimal"},
           {"inf", "two finite numbers (decimal"},
           {" 0.001", "two finite numbers (decimal"}}) {
    SCOPED_TRACE(r);
    const std::string csv = dir.Write("r.csv", "t,r\n0,0\n0.05," + r + "\n0.1,0\n");
    for (const char* transport : {"inproc", "lcm"}) {
      ExpectRefused(RunBin("nhms-run", {"--scenario", csv, "--controller", "pi", "--transport",
                                        transport, "--lcm-url", test::UdpmUrl(7697)}),
                    "nhms-run", {csv + ":3", says});
    }
  }
  // At the limit itself the run goes.
  const std::string edge = dir.Write("edge.csv", "t,r\n0,0\n0.05,0.048\n0.1,0\n");
  EXPECT_EQ(RunBin("nhms-run", {"--scenario", edge, "--controller", "pi", "--json"}).exit_code(),
            0);
}

TEST(SmallerItems, ABadCsvLineIsQuotedShortAndEscaped) {
  const TempDir dir;
  const std::string line = "0.05," + std::string(2 << 20, 'x') + "\x1b[2J\x1b]0;owned\x07";
  const std::string csv = dir.Write("long.csv", "t,r\n0,0\n" + line + "\n0.1,0\n");
  const ProgramResult run = RunBin("nhms-run", {"--scenario", csv, "--controller", "pi"});
  ExpectRefused(run, "nhms-run", {csv + ":3", "bytes in all"});
  EXPECT_LT(run.err.size(), 400u);
  EXPECT_EQ(run.err.find('\x1b'), std::string::npos);
  const std::string header = dir.Write("header.csv", "t,u\x1b[31m\n0,1\n");
  const ProgramResult sim =
      RunBin("nhms-sim", {"--open-loop", header, "--output", dir.Path("o.csv")});
  ExpectRefused(sim, "nhms-sim", {header + ":1", "\\x1b[31m"});
}

// A log of one pi run (nhms-run --log), rewritten with `edit` applied to each event.
std::string RewrittenLog(const TempDir& dir, const std::string& name,
                         const std::function<void(EventLogWriter&, const LoggedEvent&)>& edit) {
  const std::string original = dir.Path("original.lcm");
  if (!fs::exists(original)) {
    EXPECT_EQ(RunBin("nhms-run", {"--controller", "pi", "--duration", "0.1", "--log", original})
                  .exit_code(),
              0);
  }
  const std::string path = dir.Path(name);
  EventLogWriter out(path);
  ReadEventLog(original, [&](const LoggedEvent& event) { edit(out, event); });
  out.Close();
  return path;
}

TEST(SmallerItems, NhmsReportSkipsAndCountsAnUndecodableSensorEvent) {
  const TempDir dir;
  bool inserted = false;
  const std::string log =
      RewrittenLog(dir, "stray.lcm", [&](EventLogWriter& out, const LoggedEvent& e) {
        out.WriteBytes(e.channel, e.timestamp, e.data, e.size);
        if (!inserted && e.channel == "NHMS_SENSOR") {
          const char garbage[] = "a stray packet";
          out.WriteBytes("NHMS_SENSOR", e.timestamp, garbage, sizeof garbage);
          inserted = true;
        }
      });
  const auto before = Snapshot({log});
  const ProgramResult run = RunBin("nhms-report", {log, "--windows", "0-0.1", "--json"});
  EXPECT_EQ(run.exit_code(), 0) << run.err;
  EXPECT_NE(run.err.find("skipped 1 event(s) that do not decode"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("on NHMS_SENSOR does not decode as nhms.sensor_t (15 bytes)"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.out.find("\"controller\":\"pi\""), std::string::npos) << run.out;
  ExpectUnchanged(before);
}

TEST(SmallerItems, ALogWhoseSimStatusHasNoValveRangeIsRefusedClearly) {
  const TempDir dir;
  for (const double u_max : {0.0, -10.0, std::nan("")}) {
    const std::string log =
        RewrittenLog(dir, "status.lcm", [&](EventLogWriter& out, const LoggedEvent& e) {
          if (e.channel != "NHMS_SIM_STATUS") {
            out.WriteBytes(e.channel, e.timestamp, e.data, e.size);
            return;
          }
          sim_status_t status;
          ASSERT_GT(status.decode(e.data, 0, e.size), 0);
          status.u_max = u_max;
          out.Write(e.channel, e.timestamp, status);
        });
    ExpectRefused(RunBin("nhms-report", {log}), "nhms-report",
                  {log, "on NHMS_SIM_STATUS", "u_max", "must be finite and > 0"});
  }
}

TEST(SmallerItems, ALineBudgetCountsWhatItLeavesOut) {
  LineBudget budget(3, std::chrono::seconds(60));
  const auto t0 = std::chrono::steady_clock::time_point{} + std::chrono::hours(1);
  int printed = 0;
  for (int i = 0; i < 1000; ++i) printed += budget.Take(t0 + std::chrono::milliseconds(i)) ? 1 : 0;
  EXPECT_EQ(printed, 3);
  EXPECT_EQ(budget.left_out_total(), 997);
  ASSERT_TRUE(budget.Take(t0 + std::chrono::seconds(61)));  // a new window
  EXPECT_EQ(budget.LeftOutNote(), " (997 more left out since the last)");
  EXPECT_EQ(budget.LeftOutNote(), "");
}

// nhms-run's children (nhms-sim, nhms-ctrl, a --controller-command) inherit no descriptor but
// stdin, stdout and stderr: not its LCM sockets, which LCM opens without close-on-exec.
TEST(SmallerItems, AChildProcessInheritsOnlyItsThreeStandardDescriptors) {
  const int inheritable = ::open("/dev/null", O_RDONLY);  // as LCM's sockets: no O_CLOEXEC
  ASSERT_GE(inheritable, 3);
  ASSERT_LT(inheritable, 10);  // the shell keeps its own from 10
  const std::string fd = "/proc/self/fd/" + std::to_string(inheritable);
  ASSERT_TRUE(fs::exists(fd));
  const TempDir dir;
  const std::string answer = dir.Path("answer");
  // The shell's builtin test looks at the shell's own descriptors.
  ChildProcess child(
      "fd test", "/bin/sh",
      {"-c", "if [ -e " + fd + " ]; then echo inherited; else echo closed; fi > " + answer});
  ASSERT_TRUE(child.WaitFor(std::chrono::seconds(10)));
  ::close(inheritable);
  EXPECT_EQ(ReadFile(answer), "closed\n");
  // The shell's stdout and stderr it has: the test can tell.
  ChildProcess standard("fd test", "/bin/sh",
                        {"-c", "if [ -e /proc/self/fd/2 ]; then echo inherited; fi > " + answer});
  ASSERT_TRUE(standard.WaitFor(std::chrono::seconds(10)));
  EXPECT_EQ(ReadFile(answer), "inherited\n");
}

}  // namespace
}  // namespace nhms::robustness
