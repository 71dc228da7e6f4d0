// `stable` judged on every hold of the reference (docs/control.md "Stability, as judged"), by the
// real nhms-run: a loop that rings at the end of a mid-run hold is not stable and the hold is
// named, though its last hold is quiet; a run with no hold long enough is not judged (null), never
// unstable; the paper scenario's five controllers stay stable on all nine of its holds.

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/background_program.h"
#include "support/model_text.h"
#include "support/temp_dir.h"

namespace nhms::test {
namespace {

nlohmann::json RunJson(const std::vector<std::string>& args) {
  std::vector<std::string> all = args;
  all.push_back("--json");
  const ProgramResult run = RunToEnd(BinPath("nhms-run"), all);
  EXPECT_EQ(run.exit_code(), 0) << run.err;
  return nlohmann::json::parse(run.out);
}

// Issue 19, item 3: mass 123 kg, bulk modulus 3.5e8 Pa, flow gain 2.492e-7, supply 80 bar and
// every LuGre value x2. On it pi rings at about 10.7 Hz at the end of the 1 s holds at 1, 2 and
// 3 s (1.4 to 4 mm, 1 to 3 V peak to peak) but is quiet by the end of the last, 4 s, hold.
std::string RingingModel() {
  std::string text = DefaultModelText();
  text = WithNumeric(text, "bulk_modulus", "3.5e8");
  text = WithNumeric(text, "flow_gain", "2.492e-7");
  text = WithNumeric(text, "supply_pressure", "80e5");
  text = WithNumeric(text, "sigma0", "11760");
  text = WithNumeric(text, "sigma1", "216");
  text = WithNumeric(text, "sigma2", "1000");
  text = WithNumeric(text, "f_coulomb", "200");
  text = WithNumeric(text, "f_static", "400");
  text = WithNumeric(text, "v_stribeck", "0.002");
  return Replace(text, "<inertial pos=\"0 0 0\" mass=\"41\"",
                 "<inertial pos=\"0 0 0\" mass=\"123\"");
}

constexpr char kSteps[] = "t,r\n0,0\n1,0.01\n2,-0.01\n3,0.02\n4,0.005\n8,0.005\n";

TEST(StabilityHolds, ARingingMidRunHoldIsNotStableAndIsNamed) {
  const TempDir dir;
  const nlohmann::json run =
      RunJson({"--controller", "pi", "--model", dir.Write("ringing.xml", RingingModel()),
               "--scenario", dir.Write("steps.csv", kSteps)})["runs"][0];
  EXPECT_EQ(run["stable"], false) << run.dump();
  const std::string reason = run["stability"]["reason"].get<std::string>();
  EXPECT_EQ(reason.rfind("the hold at t = 1.", 0), 0u) << reason;
  EXPECT_NE(reason.find("did not settle: e swings "), std::string::npos) << reason;
  // Every hold judged, with its figures: the first three after a step ring, the last is quiet.
  const nlohmann::json& holds = run["stability"]["holds"];
  ASSERT_EQ(holds.size(), 5u) << holds.dump();
  EXPECT_EQ(holds[0]["settled"], true) << holds[0];  // 0-1 s at 0 mm, before any step
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(holds[i]["settled"], false) << holds[i];
    EXPECT_GT(holds[i]["error_swing"].get<double>(), 2.4e-3) << holds[i];
    EXPECT_GT(holds[i]["u_swing"].get<double>(), 0.9) << holds[i];
  }
  const nlohmann::json& last = holds[4];
  EXPECT_EQ(last["settled"], true) << last;
  EXPECT_LT(last["max_error"].get<double>(), 2e-4) << last;
  EXPECT_EQ(last["judged_s"], nlohmann::json::array({7.5, 8.0})) << last;
}

TEST(StabilityHolds, ARunWithNoHoldLongEnoughIsNotJudged) {
  // Issue 19, item 2: 1 s of the paper scenario is all sine.
  const nlohmann::json run = RunJson({"--controller", "pi", "--duration", "1"})["runs"][0];
  EXPECT_TRUE(run["stable"].is_null()) << run.dump();
  EXPECT_NE(run["stability"]["reason"].get<std::string>().find("not judged"), std::string::npos)
      << run.dump();
  EXPECT_TRUE(run["stability"]["holds"].empty()) << run.dump();
  EXPECT_EQ(run["longest_saturation_s"], 0.0) << run.dump();
}

TEST(StabilityHolds, ThePaperScenarioIsStableOnEveryHoldForEveryController) {
  const nlohmann::json runs = RunJson({"--controller", "all"})["runs"];
  ASSERT_EQ(runs.size(), 5u);
  for (const nlohmann::json& run : runs) {
    SCOPED_TRACE(run["controller"].get<std::string>());
    EXPECT_EQ(run["stable"], true) << run["stability"].dump();
    // The six steps of 3-9 s and the holds at 9-10, 10-11 and 11-12 s.
    ASSERT_EQ(run["stability"]["holds"].size(), 9u) << run["stability"].dump();
    EXPECT_EQ(run["stability"]["holds"][8]["judged_s"], nlohmann::json::array({11.5, 12.0}));
    EXPECT_EQ(run["saturated_share"], 0.0);
    EXPECT_EQ(run["longest_saturation_s"], 0.0);
  }
}

}  // namespace
}  // namespace nhms::test
