// A sweep's outputs show a window the run did not cover as not computed, every one alike: empty
// in the CSV, null in the JSON lines, "-" in the table, a blank cell in the heatmap, whose title
// names the window it draws; and what each run covered.

#include "nhms/sweep/sweep_outputs.h"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/sweep/python_program.h"

#include "support/background_program.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms {
namespace {

WindowMetrics Computed(double mpa) {
  WindowMetrics m;
  m.computed = true;
  m.mpa = mpa;
  m.apa = mpa / 10;
  m.rms = 2 * mpa;
  m.max = 4 * mpa;
  m.samples = 1800;
  return m;
}

// A run of a 2 x 2 grid (mass, bulk_modulus) on the paper scenario; the one with `fault` stopped
// early and computed neither window.
SweepRow Row(double mass, double bulk, const std::string& fault = "") {
  SweepRow row;
  row.case_name = "mass=" + std::to_string(mass) + " bulk=" + std::to_string(bulk);
  row.parameters = {{"mass", mass}, {"bulk_modulus", bulk}};
  row.controller = "pi";
  row.scenario = "paper";
  const std::vector<TimeWindow> windows = PaperWindows();
  if (fault.empty()) {
    row.span = TimeSpan{0, 12};
    row.windows = {{"0-9", Computed(1e-3 * mass)}, {"9-11", Computed(1e-4 * mass)}};
    row.stable = true;
  } else {
    for (const auto& [window, m] : NotComputed(windows)) row.windows.emplace_back(window.label, m);
    row.fault = fault;
    row.stable = false;  // as RunSweepCase marks a faulted run
  }
  row.u_max_abs = 3.0;
  return row;
}

// A row too short to judge: stable empty in the CSV, null in the JSON lines, "-" in the table.
TEST(SweepOutputs, ARowNotJudgedIsEmptyNullAndADash) {
  SweepRow row = Row(80, 1e9);
  row.stable.reset();
  row.stability = "not judged: the reference holds for no stretch of 0.8 s";
  EXPECT_NE(CsvLine(row, {"0-9", "9-11"}).find(",3,0,,not judged: "), std::string::npos)
      << CsvLine(row, {"0-9", "9-11"});
  EXPECT_TRUE(ToJson(row)["stable"].is_null());
  EXPECT_FALSE(SweepRowFromJson(ToJson(row), "test").stable.has_value());
  const std::string table = FormatSweepTable({row});
  EXPECT_EQ(table.substr(table.size() - 3), " -\n") << table;
}

std::vector<SweepRow> Grid() {
  return {Row(80, 1e9), Row(80, 2e9), Row(160, 1e9), Row(160, 2e9, "t = 3.2 s: y not finite")};
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(SweepOutputs, AWindowNotComputedIsEmptyInTheCsv) {
  const test::TempDir dir;
  WriteSweepCsv(dir.Path("rows.csv"), Grid());
  const std::vector<std::string> lines = Lines(test::ReadFile(dir.Path("rows.csv")));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0],
            "case,mass,bulk_modulus,controller,scenario,span_begin_s,span_end_s,mpa_0-9,apa_0-9,"
            "rms_0-9,max_0-9,mpa_9-11,apa_9-11,rms_9-11,max_9-11,u_max_abs,saturated_share,"
            "stable,stability,fault");
  EXPECT_NE(lines[1].find(",pi,paper,0,12,0.080000000000000002,"), std::string::npos) << lines[1];
  // The faulted run: no span, eight empty figures, never zeros.
  EXPECT_NE(lines[4].find(",pi,paper,,,,,,,,,,,3,0,0,,t = 3.2 s: y not finite"), std::string::npos)
      << lines[4];
}

TEST(SweepOutputs, AWindowNotComputedIsNullInTheJsonLinesAndReadBackSo) {
  const nlohmann::ordered_json json = ToJson(Grid()[3]);
  EXPECT_TRUE(json["windows"]["0-9"].is_null()) << json;
  EXPECT_TRUE(json["windows"]["9-11"].is_null()) << json;
  EXPECT_TRUE(json["span_s"].is_null()) << json;
  const nlohmann::ordered_json whole = ToJson(Grid()[0]);
  EXPECT_EQ(whole["span_s"], nlohmann::ordered_json::array({0.0, 12.0}));
  EXPECT_DOUBLE_EQ(whole["windows"]["0-9"]["mpa"].get<double>(), 0.08);
  // The Dask engine's round trip keeps what was and was not computed.
  const SweepRow back = SweepRowFromJson(json, "test");
  ASSERT_EQ(back.windows.size(), 2u);
  EXPECT_FALSE(back.windows[0].second.computed);
  EXPECT_FALSE(back.span.has_value());
  EXPECT_EQ(ToJson(back), json);
  EXPECT_EQ(ToJson(SweepRowFromJson(whole, "test")), whole);
}

TEST(SweepOutputs, AWindowNotComputedIsADashInTheTable) {
  const std::vector<std::string> lines = Lines(FormatSweepTable(Grid()));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_NE(lines[0].find("run [s]"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find(" 0-12 "), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("8.000e-02"), std::string::npos) << lines[1];
  const std::string& faulted = lines[4];
  EXPECT_EQ(faulted.find("e-"), std::string::npos) << faulted;
  EXPECT_EQ(faulted.find("e+"), std::string::npos) << faulted;
  EXPECT_NE(faulted.find("            -            -"), std::string::npos) << faulted;
}

// scripts/plot_sweep.py on `rows`: what it says of each PNG.
std::string Heatmaps(const std::vector<SweepRow>& rows, const test::TempDir& dir) {
  WriteSweepCsv(dir.Path("rows.csv"), rows);
  const test::ProgramResult plot = test::RunToEnd(
      PythonInterpreter(), {std::string(NHMS_SOURCE_DIR) + "/scripts/plot_sweep.py",
                            dir.Path("rows.csv"), dir.Path("plots"), "mass", "bulk_modulus"});
  EXPECT_EQ(plot.exit_code(), 0) << plot.err;
  return plot.out;
}

TEST(SweepOutputs, AWindowNotComputedIsABlankCellAndTheTitleNamesTheWindowDrawn) {
  const test::TempDir dir;
  const std::string said = Heatmaps(Grid(), dir);
  EXPECT_NE(said.find("heatmap_mass_bulk_modulus.png: MPA 0-9 s; blank cells: 1 fault"),
            std::string::npos)
      << said;
  // Rows whose first window no run computed: the heatmap draws the next one and says so.
  std::vector<SweepRow> rows = Grid();
  for (SweepRow& row : rows) {
    row.windows[0].second = NotComputed({PaperWindows()[0]}).front().second;
  }
  rows[1].windows[1].second = NotComputed({PaperWindows()[1]}).front().second;
  const std::string next = Heatmaps(rows, dir);
  EXPECT_NE(next.find(": MPA 9-11 s; blank cells: 1 fault, 1 not computed"), std::string::npos)
      << next;
}

}  // namespace
}  // namespace nhms
