// A run that goes unstable stops with exit code 3 and one line giving the time of the fault and
// the last finite state, never a table or a JSON summary of NaN: nhms-run in process, and over
// LCM, where nhms-sim says it and nhms-run names the child that died. nhms-sim alone:
// tests/plant/sim_input_test.cc SimInput.DivergingStateStopsWithTimeAndState.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "support/background_program.h"
#include "support/loopback_route.h"
#include "support/model_text.h"
#include "support/one_line_error.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms::robustness {
namespace {

using test::BinPath;
using test::DefaultModelText;
using test::ExpectOneLineError;
using test::ProgramResult;
using test::ReadFile;
using test::RunToEnd;
using test::TempDir;
using test::WithNumeric;

// The value after "NAME=" at or after `from` in `text`, parsed; NaN if absent.
double ValueOf(const std::string& text, const std::string& name, std::size_t from = 0) {
  const std::size_t at = text.find(" " + name + "=", from);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + name.size() + 2, nullptr);
}

// `line` (one line of stderr, "PROGRAM: ...") gives the fault's time, then the last finite state
// at an earlier time with every state finite.
void ExpectTimeAndLastFiniteState(const std::string& line, const std::string& program) {
  std::smatch times;
  ASSERT_TRUE(std::regex_search(
      line, times,
      std::regex("^" + program +
                 R"(: t=([0-9.e+-]+) s: .*; last finite state at t=([0-9.e+-]+) s: [^\n]*$)")))
      << line;
  const double fault = std::stod(times[1]), last = std::stod(times[2]);
  EXPECT_GT(fault, 0);
  EXPECT_LT(last, fault);
  EXPECT_LT(fault, 12.0);  // within the paper scenario
  const std::size_t state = line.find("last finite state");
  for (const char* name : {"y", "v", "z", "x_v", "w_v", "p_a", "p_b"}) {
    EXPECT_TRUE(std::isfinite(ValueOf(line, name, state))) << name << " in " << line;
  }
}

void ExpectFaultWithLastFiniteState(const ProgramResult& run) {
  ExpectOneLineError(run, "nhms-run", 3, {"last finite state at t="});
  EXPECT_EQ(run.out, "") << "a summary of a run that diverged";
  ExpectTimeAndLastFiniteState(run.err.substr(0, run.err.find('\n')), "nhms-run");
}

// Backstepping gains 1e4 times the shipped ones, with the pressure loop ideal (no valve
// saturation to hold the load back): the outer loop outruns the 5 ms sample and the load is
// thrown against its end stop harder each period.
TEST(Divergence, HugeControllerGainStopsTheRunWithExit3) {
  const TempDir dir;
  std::string config = ReadFile(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
  config = std::regex_replace(config, std::regex(R"(\n    l1: \d+ )"), "\n    l1: 7e5 ");
  config = std::regex_replace(config, std::regex(R"(\n    l2: \d+ )"), "\n    l2: 7e5 ");
  ASSERT_NE(config.find("l1: 7e5"), std::string::npos);
  ASSERT_NE(config.find("l2: 7e5"), std::string::npos);
  ExpectFaultWithLastFiniteState(RunToEnd(
      BinPath("nhms-run"), {"--config", dir.Write("huge_gain.yaml", config), "--controller",
                            "casc-lugre", "--ideal-inner-loop", "--json"}));
}

std::string StiffModel(const TempDir& dir) {
  return dir.Write("stiff.xml", WithNumeric(DefaultModelText(), "bulk_modulus", "7e14"));
}

// A bulk modulus 1e6 times too large puts the hydraulic mode far outside RK4's stability
// region at 0.25 ms: the plant itself diverges under the shipped controller.
TEST(Divergence, StiffPlantStopsTheRunWithExit3) {
  const TempDir dir;
  ExpectFaultWithLastFiniteState(RunToEnd(
      BinPath("nhms-run"), {"--model", StiffModel(dir), "--controller", "casc-lugre", "--json"}));
}

// The same plant behind LCM: nhms-sim stops with exit code 3 and its line, nhms-run names it
// as the child that died and exits 3 itself.
TEST(Divergence, StiffPlantOverLcmStopsTheSimAndTheRunWithExit3) {
  ASSERT_TRUE(test::MulticastRoutedThroughLoopback());
  const TempDir dir;
  const ProgramResult run = RunToEnd(
      BinPath("nhms-run"), {"--transport", "lcm", "--lcm-url", test::UdpmUrl(7681), "--model",
                            StiffModel(dir), "--controller", "casc-lugre", "--json"});
  EXPECT_EQ(run.exit_code(), 3) << run.err;
  EXPECT_EQ(run.out, "") << "a summary of a run that diverged";
  // Two lines: the sim's, then the run's.
  ASSERT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 2) << run.err;
  const std::size_t second = run.err.find('\n') + 1;
  ExpectTimeAndLastFiniteState(run.err.substr(0, second - 1), "nhms-sim");
  EXPECT_EQ(run.err.rfind("nhms-run: nhms-sim (casc-lugre) died: exit code 3", second), second)
      << run.err;
}

}  // namespace
}  // namespace nhms::robustness
