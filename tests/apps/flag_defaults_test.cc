// Each default is written once, in the library's option structs: nhms-sim's help text shows
// theirs and a run without the flag runs at it, so changing one struct changes every program.

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/control_period.h"
#include "nhms/experiment/lcm_experiment.h"
#include "nhms/experiment/open_loop_experiment.h"
#include "nhms/fmu/fmu_package.h"
#include "nhms/nodes/lockstep_sim.h"
#include "nhms/nodes/realtime_sim.h"
#include "nhms/nodes/sim_node.h"

#include "support/background_program.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms {
namespace {

using test::BinPath;
using test::RunToEnd;

// The default nhms-sim's help text gives `flag` ("--rate FLOAT=200"); NaN if it gives none.
double HelpDefault(const std::string& help, const std::string& flag) {
  std::smatch m;
  if (!std::regex_search(help, m, std::regex(flag + R"( [A-Z]+=(\S+))"))) {
    ADD_FAILURE() << flag << " shows no default in:\n" << help;
    return std::nan("");
  }
  return std::stod(m[1]);
}

TEST(FlagDefaults, SimHelpShowsTheLibrarysDefaults) {
  const test::ProgramResult run = RunToEnd(BinPath("nhms-sim"), {"--help"});
  ASSERT_EQ(run.exit_code(), 0) << run.err;
  EXPECT_DOUBLE_EQ(HelpDefault(run.out, "--rate"), 1 / SimOptions{}.period_s);
  EXPECT_EQ(HelpDefault(run.out, "--watchdog-ms"), SimOptions{}.takeover_after.count());
  EXPECT_EQ(HelpDefault(run.out, "--lockstep-timeout-ms"), LockstepOptions{}.timeout.count());
  EXPECT_EQ(HelpDefault(run.out, "--lockstep-retries"), LockstepOptions{}.retries);
}

TEST(FlagDefaults, TheLibrarysStructsShareOneValueEach) {
  EXPECT_EQ(SimOptions{}.period_s, kDefaultControlPeriodS);
  EXPECT_EQ(LcmExperimentOptions{}.period_s, kDefaultControlPeriodS);
  EXPECT_EQ(OpenLoopOptions{}.rate_hz, 1 / kDefaultControlPeriodS);
  EXPECT_EQ(kFmuDefaultStepS, kDefaultControlPeriodS);
  EXPECT_EQ(RealtimeOptions{}.watchdog, SimOptions{}.takeover_after);
}

// A run without --rate samples at the default period: rows 0, T, 2T, ..., the duration.
TEST(FlagDefaults, AnOpenLoopRunWithoutRateRunsAtTheDefaultPeriod) {
  test::TempDir dir;
  { std::ofstream(dir.Path("u.csv")) << "t,u\n0,0.5\n"; }
  const double duration = 0.1;
  const test::ProgramResult run = RunToEnd(
      BinPath("nhms-sim"),
      {"--open-loop", dir.Path("u.csv"), "--output", dir.Path("out.csv"), "--duration", "0.1"});
  ASSERT_EQ(run.exit_code(), 0) << run.err;
  std::istringstream rows(test::ReadFile(dir.Path("out.csv")));
  std::string row;
  std::getline(rows, row);  // the header
  std::vector<double> times;
  while (std::getline(rows, row)) times.push_back(std::stod(row.substr(0, row.find(','))));
  const double period = SimOptions{}.period_s;
  ASSERT_EQ(times.size(), static_cast<std::size_t>(std::lround(duration / period)) + 1);
  EXPECT_NEAR(times[1] - times[0], period, 1e-12);
  EXPECT_NEAR(times.back(), duration, 1e-9);
}

}  // namespace
}  // namespace nhms
