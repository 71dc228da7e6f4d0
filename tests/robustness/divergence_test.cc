// A run that goes unstable stops with exit code 3 and one line giving the time of the fault and
// the last finite state, never a table or a JSON summary of NaN. nhms-run in process here; the
// same through nhms-sim alone: tests/plant/sim_input_test.cc SimInput.DivergingStateStopsWithTimeAndState.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <regex>
#include <string>

#include "robustness_support.h"

namespace nhms::robustness {
namespace {

using nhms::testing::DefaultModelText;
using nhms::testing::ReadFile;
using nhms::testing::TempDir;
using nhms::testing::WithNumeric;

// The value after "NAME=" at or after `from` in `text`, parsed; NaN if absent.
double ValueOf(const std::string& text, const std::string& name, std::size_t from = 0) {
  const std::size_t at = text.find(" " + name + "=", from);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + name.size() + 2, nullptr);
}

// The fault's time, then the last finite state at an earlier time with every state finite.
void ExpectFaultWithLastFiniteState(const ProgramRun& run) {
  ExpectOneLineError(run, "nhms-run", 3, {"last finite state at t="});
  EXPECT_EQ(run.out, "") << "a summary of a run that diverged";
  std::smatch times;
  ASSERT_TRUE(std::regex_search(run.err, times,
                                std::regex(R"(^nhms-run: t=([0-9.e+-]+) s: .*last finite state at t=([0-9.e+-]+) s:)")))
      << run.err;
  const double fault = std::stod(times[1]), last = std::stod(times[2]);
  EXPECT_GT(fault, 0);
  EXPECT_LT(last, fault);
  EXPECT_LT(fault, 12.0);  // within the paper scenario
  const std::size_t state = run.err.find("last finite state");
  for (const char* name : {"y", "v", "z", "x_v", "w_v", "p_a", "p_b"}) {
    EXPECT_TRUE(std::isfinite(ValueOf(run.err, name, state))) << name << " in " << run.err;
  }
}

// Backstepping gains 1e4 times the shipped ones, with the pressure loop ideal (no valve
// saturation to hold the load back): the outer loop outruns the 5 ms sample and the load is
// thrown against its end stop harder each period.
TEST(Divergence, HugeControllerGainStopsTheRunWithExit3) {
  const TempDir dir;
  std::string config = ReadFile(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
  config = std::regex_replace(config, std::regex(R"(\n    l1: 70 )"), "\n    l1: 7e5 ");
  config = std::regex_replace(config, std::regex(R"(\n    l2: 70 )"), "\n    l2: 7e5 ");
  ASSERT_NE(config.find("l1: 7e5"), std::string::npos);
  ASSERT_NE(config.find("l2: 7e5"), std::string::npos);
  ExpectFaultWithLastFiniteState(RunProgram(
      "nhms-run", {"--config", dir.Write("huge_gain.yaml", config), "--controller", "casc-lugre",
                   "--ideal-inner-loop", "--json"}));
}

// A bulk modulus 1e6 times too large puts the hydraulic mode far outside RK4's stability
// region at 0.1 ms: the plant itself diverges under the shipped controller.
TEST(Divergence, StiffPlantStopsTheRunWithExit3) {
  const TempDir dir;
  const std::string model = dir.Write(
      "stiff.xml", WithNumeric(DefaultModelText(), "bulk_modulus", "7e14"));
  ExpectFaultWithLastFiniteState(
      RunProgram("nhms-run", {"--model", model, "--controller", "casc-lugre", "--json"}));
}

}  // namespace
}  // namespace nhms::robustness
