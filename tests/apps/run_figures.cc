#include "run_figures.h"

#include <gtest/gtest.h>

namespace nhms::test {

int CountLines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines + (!text.empty() && text.back() != '\n');
}

std::string Describe(const ProgramResult& r) { return r.status.Describe() + ", stderr: " + r.err; }

nlohmann::json RunJson(const std::vector<std::string>& args, const std::vector<std::string>& env) {
  const ProgramResult r = RunToEnd(BinPath("nhms-run"), args, env);
  EXPECT_TRUE(r.status.ok()) << Describe(r);
  EXPECT_EQ(CountLines(r.out), 1) << "--json prints the summary, nothing else: " << r.out;
  return nlohmann::json::parse(r.out, nullptr, /*allow_exceptions=*/false);
}

void ExpectSameFigures(const nlohmann::json& lcm, const nlohmann::json& inproc, std::size_t runs,
                       const std::string& a_transport, const std::string& b_transport) {
  ASSERT_TRUE(lcm.contains("runs") && inproc.contains("runs")) << lcm << "\n" << inproc;
  ASSERT_EQ(lcm["runs"].size(), runs);
  ASSERT_EQ(inproc["runs"].size(), runs);
  for (std::size_t i = 0; i < runs; ++i) {
    const nlohmann::json& a = lcm["runs"][i];
    const nlohmann::json& b = inproc["runs"][i];
    const std::string name = a["controller"].get<std::string>();
    EXPECT_EQ(a["transport"], a_transport);
    EXPECT_EQ(b["transport"], b_transport);
    EXPECT_EQ(a["controller"], b["controller"]);
    EXPECT_EQ(a["ideal_inner_loop"], b["ideal_inner_loop"]) << name;
    // Every window, those without samples (null) too.
    EXPECT_EQ(a["windows"], b["windows"]) << name;
    EXPECT_EQ(a["u_max_abs"].get<double>(), b["u_max_abs"].get<double>()) << name;
    EXPECT_EQ(a["saturated_share"].get<double>(), b["saturated_share"].get<double>()) << name;
    EXPECT_EQ(a["stable"], b["stable"]) << name;
    EXPECT_EQ(a["sim_time_s"].get<double>(), b["sim_time_s"].get<double>()) << name;
    ASSERT_FALSE(a["windows"].empty()) << name;
    EXPECT_GT(a["windows"].begin().value()["mpa"].get<double>(), 0.0)
        << name << ": a run that tracked";
  }
}

}  // namespace nhms::test
