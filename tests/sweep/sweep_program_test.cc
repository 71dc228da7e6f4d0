// The real nhms-sweep: a bad spec is one line naming the file and the key (exit 2); the rows come
// out in case order whatever --jobs, bit for bit.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/background_program.h"
#include "support/one_line_error.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms::test {
namespace {

// 2 x 2 plant cases x 1 controller, runs short enough for a test.
constexpr char kSmallSweep[] =
    "controllers: [casc-lugre]\n"
    "grid:\n"
    "  mass: {factor: [1, 2]}\n"
    "  bulk_modulus: {factor: [0.5, 1.5]}\n";
constexpr char kDuration[] = "0.5";  // s

ProgramResult Sweep(const std::vector<std::string>& args) {
  return RunToEnd(BinPath("nhms-sweep"), args, {}, std::chrono::seconds(120));
}

struct BadSpec {
  const char* yaml;
  std::vector<std::string> fragments;  // besides the file's path
};

TEST(SweepProgram, ABadSpecIsOneLineNamingTheFileAndTheKey) {
  const std::vector<BadSpec> cases = {
      {"controllers: [pi]\nbogus: 1\n", {"key 'bogus' is not a known key", "(line 2)"}},
      {"scenarios: [paper]\n", {"key 'controllers' is missing"}},
      {"controllers: pi\n", {"key 'controllers' must be a non-empty list"}},
      {"controllers: [pi\n", {"yaml-cpp"}},
      {"controllers: [pi]\ncontrollers: [casc]\n", {"key 'controllers' appears twice"}},
      {"controllers: [pid]\n", {"controllers: unknown controller 'pid'"}},
      {"controllers: [pi]\nscenarios: [papr]\n", {"scenarios:", "papr"}},
      {"controllers: [pi]\nduration: -1\n", {"key 'duration' must be > 0"}},
      {"controllers: [pi]\ncases:\n  - name: a\n    set: {mass: {factr: 2}}\n",
       {"key 'cases[0].set.mass.factr' is not a known key"}},
      {"controllers: [pi]\ncases:\n  - name: a\n    set: {mass: {factor: 2, value: 80}}\n",
       {"key 'cases[0].set.mass' must hold exactly one of factor, value"}},
      {"controllers: [pi]\ncases:\n  - name: a\n    set: {mas: {factor: 2}}\n",
       {"case 'a'", "override 'mas' is not a parameter"}},
      {"controllers: [pi]\ncases:\n  - name: a\n    set: {sensor_position_std: {value: -1}}\n",
       {"case 'a'", "custom numeric 'sensor_position_std' must be >= 0"}},
      {"controllers: [pi]\ncases:\n  - set: {mass: {factor: 2}}\n",
       {"key 'cases[0].name' is missing"}},
      {"controllers: [pi]\ngrid:\n  mass: {factor: [1, heavy]}\n",
       {"key 'grid.mass.factor[1]' must be a number (got 'heavy')"}},
      {"controllers: [pi]\ngrid:\n  mass: {factor: [1, .nan]}\n",
       {"key 'grid.mass.factor[1]' must be finite"}},
      {"controllers: [pi]\nrandom: {count: 2, seed: 1}\n", {"key 'random.box' is missing"}},
      {"controllers: [pi]\nrandom: {count: 2.5, seed: 1, box: {mass: {factor: [1, 2]}}}\n",
       {"key 'random.count' must be a whole number"}},
      {"controllers: [pi]\nrandom: {count: 2, seed: 1, box: {mass: {factor: [2, 1]}}}\n",
       {"key 'random.box.mass' must be [lo, hi] with lo <= hi"}},
  };
  const TempDir dir;
  for (const BadSpec& c : cases) {
    SCOPED_TRACE(c.yaml);
    const std::string spec = dir.Write("spec.yaml", c.yaml);
    std::vector<std::string> fragments = c.fragments;
    fragments.push_back(spec + ": ");
    ExpectOneLineError(Sweep({spec}), "nhms-sweep", 2, fragments);
  }
}

TEST(SweepProgram, RowsComeInCaseOrderWhateverTheJobs) {
  const TempDir dir;
  const std::string spec = dir.Write("spec.yaml", kSmallSweep);
  for (const char* jobs : {"1", "2", "3"}) {
    const ProgramResult run = Sweep({spec, "--duration", kDuration, "--jobs", jobs, "--csv",
                                     dir.Path(std::string("rows") + jobs + ".csv"), "--jsonl",
                                     dir.Path(std::string("rows") + jobs + ".jsonl")});
    ASSERT_EQ(run.exit_code(), 0) << run.err;
  }
  const std::string csv = ReadFile(dir.Path("rows1.csv"));
  const std::string jsonl = ReadFile(dir.Path("rows1.jsonl"));
  EXPECT_EQ(csv, ReadFile(dir.Path("rows2.csv")));
  EXPECT_EQ(csv, ReadFile(dir.Path("rows3.csv")));
  EXPECT_EQ(jsonl, ReadFile(dir.Path("rows2.jsonl")));
  EXPECT_EQ(jsonl, ReadFile(dir.Path("rows3.jsonl")));
  // The header, then the cases in grid order, the last axis fastest.
  std::vector<std::string> lines;
  for (std::size_t at = 0, end; (end = csv.find('\n', at)) != std::string::npos; at = end + 1) {
    lines.push_back(csv.substr(at, end - at));
  }
  ASSERT_EQ(lines.size(), 5u) << csv;
  // The paper's windows lie beyond a 0.5 s run: its figures are over 0-0.5 s, and say so.
  EXPECT_EQ(lines[0].rfind("case,mass,bulk_modulus,controller,scenario,span_begin_s,span_end_s,"
                           "mpa_0-0.5,apa_0-0.5,rms_0-0.5,max_0-0.5,u_max_abs,",
                           0),
            0u)
      << lines[0];
  EXPECT_EQ(
      lines[1].rfind("\"mass x1, bulk_modulus x0.5\",41,350000000,casc-lugre,paper,0,0.5,", 0), 0u)
      << lines[1];
  EXPECT_EQ(lines[2].rfind("\"mass x1, bulk_modulus x1.5\",41,1050000000,", 0), 0u);
  EXPECT_EQ(lines[3].rfind("\"mass x2, bulk_modulus x0.5\",82,350000000,", 0), 0u);
  EXPECT_EQ(lines[4].rfind("\"mass x2, bulk_modulus x1.5\",82,1050000000,", 0), 0u);
}

// --progress: the count, rate and time left on stderr though it is no terminal here, and the
// last line the whole count; without it (no terminal) nothing. --set reaches every run: no gains,
// no voltage.
TEST(SweepProgram, ProgressSaysCountRateAndTimeLeftAndSetReachesEveryRun) {
  const TempDir dir;
  const std::string spec = dir.Write("spec.yaml",
                                     "controllers: [pi]\ngrid:\n  mass: {factor: "
                                     "[1, 2, 3]}\n");
  const ProgramResult plain = Sweep({spec, "--duration", kDuration, "--jobs", "2"});
  ASSERT_EQ(plain.exit_code(), 0) << plain.err;
  EXPECT_EQ(plain.err, "");
  const ProgramResult shown =
      Sweep({spec, "--duration", kDuration, "--jobs", "2", "--progress", "--jsonl",
             dir.Path("off.jsonl"), "--set", "pi.kp=0", "--set", "pi.ki=0"});
  ASSERT_EQ(shown.exit_code(), 0) << shown.err;
  std::vector<std::string> lines;
  for (std::size_t at = 0, end; (end = shown.err.find('\n', at)) != std::string::npos;
       at = end + 1) {
    lines.push_back(shown.err.substr(at, end - at));
  }
  ASSERT_GE(lines.size(), 1u) << shown.err;
  EXPECT_EQ(lines.back().rfind("nhms-sweep: 3/3 runs, ", 0), 0u) << shown.err;
  EXPECT_NE(lines.back().find(" runs/s, done in "), std::string::npos) << shown.err;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    EXPECT_NE(lines[i].find(" s left"), std::string::npos) << lines[i];
  }
  const std::string rows = ReadFile(dir.Path("off.jsonl"));
  std::size_t zero_voltage = 0;
  for (std::size_t at = 0; (at = rows.find("\"u_max_abs\":0.0,", at)) != std::string::npos; ++at) {
    ++zero_voltage;
  }
  EXPECT_EQ(zero_voltage, 3u) << rows;
  ExpectOneLineError(Sweep({spec, "--set", "pi.k_p=500"}), "nhms-sweep", 2,
                     {"--set pi.k_p=500: key 'pi.k_p' is not a key of"});
}

TEST(SweepProgram, ARunCaseThatIsNotARunIsRefused) {
  ExpectOneLineError(Sweep({"--run-case", "{\"case\": 1}"}), "nhms-sweep", 2,
                     {"--run-case: not a sweep run"});
}

}  // namespace
}  // namespace nhms::test
