// Every program with --lcm-url takes $LCM_DEFAULT_URL when the flag is not given, as LCM's own
// tools do (docs/interfaces.md). A URL with ttl=1 is refused by name before any traffic, so a
// program that names it has read it; nhms-spy listening on the variable's port shows it positively.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/background_program.h"
#include "support/loopback_route.h"
#include "support/one_line_error.h"

namespace nhms {
namespace {

using test::BinPath;
using test::ExpectOneLineError;
using test::ProgramResult;
using test::RunToEnd;

constexpr char kRefusedUrl[] = "udpm://239.255.76.67:7691?ttl=1";

struct ProgramCase {
  std::string program;
  std::vector<std::string> args;
};

TEST(DefaultLcmUrl, EveryProgramTakesTheVariableWhenNoFlagIsGiven) {
  const std::vector<ProgramCase> programs = {
      {"nhms-sim", {"--mode", "realtime", "--duration", "0.1"}},
      {"nhms-ctrl", {"--duration", "0.1"}},
      {"nhms-run", {"--transport", "lcm", "--controller", "pi", "--duration", "0.1"}},
      {"nhms-setpoint", {"5"}},
      {"nhms-spy", {"--duration", "0.1"}},
  };
  const std::string env = std::string("LCM_DEFAULT_URL=") + kRefusedUrl;
  for (const ProgramCase& c : programs) {
    SCOPED_TRACE(c.program);
    const ProgramResult run = RunToEnd(BinPath(c.program), c.args, {env});
    ExpectOneLineError(run, c.program, 2, {kRefusedUrl, "ttl=1"});
  }
}

TEST(DefaultLcmUrl, TheFlagWinsOverTheVariable) {
  ASSERT_TRUE(test::MulticastRoutedThroughLoopback());
  const std::string url = test::UdpmUrl(7692);
  const ProgramResult run = RunToEnd(BinPath("nhms-spy"), {"--duration", "0.1", "--lcm-url", url},
                                     {std::string("LCM_DEFAULT_URL=") + kRefusedUrl});
  EXPECT_EQ(run.exit_code(), 0) << run.err;
  EXPECT_NE(run.out.find(url), std::string::npos) << run.out;
}

TEST(DefaultLcmUrl, TheVariableIsUsedWhereItIsValid) {
  ASSERT_TRUE(test::MulticastRoutedThroughLoopback());
  const std::string url = test::UdpmUrl(7693);
  const ProgramResult run =
      RunToEnd(BinPath("nhms-spy"), {"--duration", "0.1"}, {"LCM_DEFAULT_URL=" + url});
  EXPECT_EQ(run.exit_code(), 0) << run.err;
  EXPECT_NE(run.out.find(url), std::string::npos) << run.out;
  const ProgramResult help = RunToEnd(BinPath("nhms-sim"), {"--help"}, {"LCM_DEFAULT_URL=" + url});
  EXPECT_NE(help.out.find(url), std::string::npos) << "--help shows the default in force";
}

}  // namespace
}  // namespace nhms
