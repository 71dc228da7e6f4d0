// nhms-run --log and nhms-report, the real programs: the log of an in-process run gives back the
// run's own figures, bit for bit, and its trace CSV; a file that is no such log exits with 2 and
// one line naming it.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "nhms/control/controller.h"
#include "nhms/core/message_text.h"
#include "nhms/transport/event_log_reader.h"
#include "nhms/transport/event_log_writer.h"
#include "nhms/transport/messages.h"

#include "support/background_program.h"
#include "support/read_file.h"

namespace nhms {
namespace {

namespace fs = std::filesystem;
using test::BinPath;
using test::ProgramResult;
using test::ReadFile;
using test::RunToEnd;

// Every figure of a run but where it ran and how long that took.
void ExpectSameFigures(const nlohmann::json& run, const nlohmann::json& report) {
  ASSERT_EQ(run["scenario"], report["scenario"]);
  ASSERT_EQ(run["runs"].size(), report["runs"].size()) << report.dump();
  for (std::size_t i = 0; i < run["runs"].size(); ++i) {
    const nlohmann::json& a = run["runs"][i];
    const nlohmann::json& b = report["runs"][i];
    EXPECT_EQ(b["transport"], "log");
    for (const char* key : {"controller", "ideal_inner_loop", "windows", "u_max_abs",
                            "saturated_share", "stable", "sim_time_s"}) {
      EXPECT_EQ(a[key], b[key]) << key << " of run " << i << ":\n" << a.dump() << "\n" << b.dump();
    }
  }
}

std::set<std::string> Pngs(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".png" && entry.file_size() > 0) {
      names.insert(entry.path().filename().string());
    }
  }
  return names;
}

// Where the events of a log start, bytes.
std::vector<std::int64_t> EventOffsets(const std::string& path) {
  std::vector<std::int64_t> offsets;
  ReadEventLog(path, [&](const LoggedEvent& e) { offsets.push_back(e.offset); });
  return offsets;
}

class ReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("nhms_report_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // One in-process run of two controllers over the whole paper scenario, logged; run once per
  // process, by the tests that need it.
  static const ProgramResult& PaperRun() {
    static const ProgramResult run =
        RunToEnd(BinPath("nhms-run"),
                 {"--controller", "casc-lugre", "--controller", "pi", "--json", "--log",
                  Path("run.lcm"), "--csv", Path("run.csv"), "--plot", Path("run_figures")});
    return run;
  }

  static std::string Path(const std::string& name) { return (dir_ / name).string(); }
  static ProgramResult Report(const std::vector<std::string>& args) {
    return RunToEnd(BinPath("nhms-report"), args);
  }
  // exit 2, nothing on stdout, one line on stderr that begins with the program and the file.
  static void ExpectRefused(const ProgramResult& r, const std::string& path,
                            const std::string& says) {
    EXPECT_EQ(r.exit_code(), 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind("nhms-report: " + path + ": ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }

  // The paper run's log cut a third of the way in, `extra_bytes` into an event: in casc-lugre's
  // run at about t = 8 s. Returns its path.
  static std::string CutPaperLog(const std::string& name, std::int64_t extra_bytes) {
    EXPECT_EQ(PaperRun().exit_code(), 0) << PaperRun().err;
    const std::vector<std::int64_t> offsets = EventOffsets(Path("run.lcm"));
    const std::int64_t cut = offsets[offsets.size() / 3] + extra_bytes;
    fs::copy_file(Path("run.lcm"), Path(name), fs::copy_options::overwrite_existing);
    fs::resize_file(Path(name), static_cast<std::uintmax_t>(cut));
    return Path(name);
  }
  // One incomplete casc-lugre run that ends before 9 s, reported with --windows 0-9,9-11:
  // neither window has figures (0-9 is covered only in part), and stderr says what the log covers.
  static void ExpectIncompleteRun(const ProgramResult& report, const std::string& log) {
    ASSERT_EQ(report.exit_code(), 0) << report.err;
    EXPECT_NE(report.err.find("nhms-report: warning: " + log +
                              ": run 1 (casc-lugre) is "
                              "incomplete: the log covers t = 0-"),
              std::string::npos)
        << report.err;
    EXPECT_NE(report.err.find("run 1 (casc-lugre): window 0-9 not computed: the log covers 0-"),
              std::string::npos)
        << report.err;
    EXPECT_NE(report.err.find("run 1 (casc-lugre): window 9-11 not computed: the log covers none"),
              std::string::npos)
        << report.err;
    const nlohmann::json json = nlohmann::json::parse(report.out);
    ASSERT_EQ(json["runs"].size(), 1u) << report.out;
    const nlohmann::json& run = json["runs"][0];
    EXPECT_EQ(run["complete"], false);
    EXPECT_TRUE(run["windows"]["9-11"].is_null()) << run.dump();
    EXPECT_TRUE(run["windows"]["0-9"].is_null()) << run.dump();
    const double end = run["span_s"][1].get<double>();
    EXPECT_GT(end, 5.0) << run.dump();
    EXPECT_LT(end, 9.0) << run.dump();
    EXPECT_EQ(run["covered_s"]["0-9"], nlohmann::json::array({0.0, end})) << run.dump();
    EXPECT_TRUE(run["covered_s"]["9-11"].is_null()) << run.dump();
  }
  // The same log with the default windows: the paper's lie beyond it, so the whole span it covers.
  static void ExpectWholeCoveredSpan(const ProgramResult& report) {
    ASSERT_EQ(report.exit_code(), 0) << report.err;
    const nlohmann::json run = nlohmann::json::parse(report.out)["runs"][0];
    const double end = run["span_s"][1].get<double>();
    ASSERT_EQ(run["windows"].size(), 1u) << run.dump();
    // Not a structured binding of *items().begin(): that proxy dies at the end of its line.
    const auto only = run["windows"].begin();
    const std::string label = only.key();
    const nlohmann::json figures = only.value();
    EXPECT_EQ(label, "0-" + nhms::FormatNumber(end, 6)) << run.dump();
    EXPECT_GT(figures["mpa"].get<double>(), 0) << run.dump();
    EXPECT_EQ(report.err.find("not computed"), std::string::npos) << report.err;
  }

  static fs::path dir_;
};

fs::path ReportTest::dir_;

TEST_F(ReportTest, TheLogOfAnInProcessRunGivesItsFiguresBitForBit) {
  const ProgramResult& paper = PaperRun();
  ASSERT_EQ(paper.exit_code(), 0) << paper.err;
  const ProgramResult report = Report(
      {Path("run.lcm"), "--json", "--csv", Path("report.csv"), "--plot", Path("report_figures")});
  ASSERT_EQ(report.exit_code(), 0) << report.err;
  const nlohmann::json run = nlohmann::json::parse(paper.out);
  ExpectSameFigures(run, nlohmann::json::parse(report.out));
  ASSERT_EQ(run["runs"].size(), 2u);
  EXPECT_EQ(run["runs"][0]["sim_time_s"], 12.0);

  // The same trace, sample for sample and digit for digit, but for the transport column.
  std::istringstream from_run(ReadFile(Path("run.csv")));
  std::istringstream from_log(ReadFile(Path("report.csv")));
  std::string a, b;
  long rows = 0;
  while (std::getline(from_run, a)) {
    ASSERT_TRUE(std::getline(from_log, b)) << "report CSV ends at row " << rows;
    const std::size_t at = a.find(",inproc,");
    if (at != std::string::npos) a.replace(at, 8, ",log,");
    ASSERT_EQ(a, b) << "row " << rows;
    ++rows;
  }
  EXPECT_FALSE(std::getline(from_log, b)) << "report CSV is longer";
  EXPECT_EQ(rows, 1 + 2 * 2400);
  EXPECT_EQ(Pngs(Path("report_figures")), Pngs(Path("run_figures")));
  EXPECT_GE(Pngs(Path("run_figures")).size(), 3u);
}

TEST_F(ReportTest, TheTableNamesTheLogItsRunsAndTheirWindows) {
  const ProgramResult run =
      RunToEnd(BinPath("nhms-run"), {"--controller", "casc-lugre", "--controller", "pi",
                                     "--duration", "2", "--log", Path("short.lcm")});
  ASSERT_EQ(run.exit_code(), 0) << run.err;
  const ProgramResult report = Report({Path("short.lcm")});
  ASSERT_EQ(report.exit_code(), 0) << report.err;
  EXPECT_NE(report.out.find("2 run(s); 800 sensor and 800 controller-state messages (0 "
                            "repeats), 0 unpaired"),
            std::string::npos)
      << report.out;
  // The run's own table, but for the transport.
  std::string expected = run.out.substr(run.out.find("controller  loop"));
  for (std::size_t at; (at = expected.find("inproc ")) != std::string::npos;) {
    expected.replace(at, 7, "log    ");
  }
  EXPECT_NE(report.out.find(expected), std::string::npos) << report.out << "\n" << expected;
}

TEST_F(ReportTest, AnIdealInnerLoopRunIsToldByTheSimStatusInTheLog) {
  const ProgramResult run =
      RunToEnd(BinPath("nhms-run"), {"--ideal-inner-loop", "--controller", "casc", "--duration",
                                     "2", "--json", "--log", Path("ideal.lcm")});
  ASSERT_EQ(run.exit_code(), 0) << run.err;
  const ProgramResult report = Report({Path("ideal.lcm"), "--json"});
  ASSERT_EQ(report.exit_code(), 0) << report.err;
  const nlohmann::json figures = nlohmann::json::parse(report.out);
  EXPECT_EQ(figures["runs"][0]["ideal_inner_loop"], true);
  ExpectSameFigures(nlohmann::json::parse(run.out), figures);
}

// The status nhms-sim publishes from seq 0 on, as far as nhms-report reads it: the valve's range.
sim_status_t SimStatusWithUMax(double u_max) {
  sim_status_t status{};
  status.u_max = u_max;
  return status;
}

TEST_F(ReportTest, ARunWithLostPeriodsIsReportedWithAWarning) {
  {
    EventLogWriter log(Path("lossy.lcm"));
    for (long k = 0; k < 400; ++k) {
      if (k == 100) continue;  // both messages of period 100 lost
      SensorSample sensor;
      sensor.t = 0.005 * k;
      ControllerState state;
      state.t = sensor.t;
      log.Write("NHMS_SENSOR", k, ToSensorMessage(sensor, k));
      log.Write("NHMS_CONTROLLER_STATE", k, ToControllerStateMessage(state, k, "casc"));
    }
    sim_status_t final_status = SimStatusWithUMax(10);
    final_status.finished = true;
    log.Write("NHMS_SIM_STATUS", 400, final_status);
    log.Close();
  }
  const ProgramResult report = Report({Path("lossy.lcm"), "--json"});
  EXPECT_EQ(report.exit_code(), 0) << report.err;
  EXPECT_EQ(report.err, "nhms-report: warning: " + Path("lossy.lcm") +
                            ": run 1 (casc) misses 1 of its 400 periods: the recorder lost "
                            "messages; its figures are over the periods it has\n");
  EXPECT_EQ(nlohmann::json::parse(report.out)["runs"][0]["controller"], "casc");
}

TEST_F(ReportTest, ARigLogIsReportedOverTheSpanItCoversWithItsRealtimeFactor) {
  // A realtime rig that lcm-logger recorded from t = 36.5 s to 40.5 s, stopped before the sim.
  {
    EventLogWriter log(Path("rig.lcm"));
    sim_status_t status = SimStatusWithUMax(10);
    status.mode = "realtime";
    for (long k = 7300; k < 8100; ++k) {
      SensorSample sensor;
      sensor.t = 0.005 * k;
      sensor.y = 0.001 * (k % 2);  // |e| = 0.5 mm about y_r = 0.5 mm
      ControllerState state;
      state.t = sensor.t;
      state.reference.y = 0.0005;
      const auto wall_us = static_cast<std::int64_t>(1.7e15 + 5000 * k);
      if (k % 20 == 0) log.Write("NHMS_SIM_STATUS", wall_us, status);
      log.Write("NHMS_SENSOR", wall_us, ToSensorMessage(sensor, k));
      log.Write("NHMS_CONTROLLER_STATE", wall_us, ToControllerStateMessage(state, k, "casc"));
    }
    log.Close();
  }
  const ProgramResult report = Report({Path("rig.lcm"), "--json"});
  ASSERT_EQ(report.exit_code(), 0) << report.err;
  EXPECT_EQ(report.err, "nhms-report: warning: " + Path("rig.lcm") +
                            ": run 1 (casc) is incomplete: the log covers t = 36.5-40.5 s of it "
                            "and ends before its sim's final status\n");
  const nlohmann::json run = nlohmann::json::parse(report.out)["runs"][0];
  EXPECT_EQ(run["span_s"], nlohmann::json::array({36.5, 40.5}));
  ASSERT_EQ(run["windows"].size(), 1u) << run.dump();
  EXPECT_DOUBLE_EQ(run["windows"]["36.5-40.5"]["mpa"].get<double>(), 0.0005) << run.dump();
  // 4 s simulated over 3.995 s between the first and the last event.
  EXPECT_NEAR(run["realtime_factor"].get<double>(), 4.0 / 3.995, 1e-9) << run.dump();
  const ProgramResult table = Report({Path("rig.lcm")});
  EXPECT_NE(table.out.find("run 1 (casc): t = 36.5-40.5 s, incomplete"), std::string::npos)
      << table.out;
  EXPECT_NE(table.out.find(" 36.5-40.5 36.5-40.5    5.000e-04"), std::string::npos) << table.out;

  // The paper's windows asked for: neither covered, neither computed, stderr says so.
  const ProgramResult paper = Report({Path("rig.lcm"), "--json", "--windows", "0-9,9-11"});
  ASSERT_EQ(paper.exit_code(), 0) << paper.err;
  const nlohmann::json asked = nlohmann::json::parse(paper.out)["runs"][0];
  EXPECT_TRUE(asked["windows"]["0-9"].is_null()) << asked.dump();
  EXPECT_TRUE(asked["windows"]["9-11"].is_null()) << asked.dump();
  EXPECT_NE(paper.err.find("run 1 (casc): window 0-9 not computed: the log covers none of it "
                           "(the run: t = 36.5-40.5 s)"),
            std::string::npos)
      << paper.err;
}

TEST_F(ReportTest, EmptyGarbageAndMissingFilesExitWith2NamingThem) {
  std::ofstream(Path("empty.lcm")).close();
  ExpectRefused(Report({Path("empty.lcm")}), Path("empty.lcm"), "empty file, not an LCM log");
  std::ofstream(Path("garbage.lcm")) << "t,y\n0,0.1\n";
  ExpectRefused(Report({Path("garbage.lcm"), "--json"}), Path("garbage.lcm"),
                "not an LCM log (no event at byte 0 of 10)");
  ExpectRefused(Report({Path("missing.lcm")}), Path("missing.lcm"),
                "cannot read the LCM event log");
}

TEST_F(ReportTest, ALogCutInsideAnEventIsReadToTheEventBeforeAndSaysWhatWasLost) {
  const std::string log = CutPaperLog("cut_inside.lcm", 10);
  const auto cut = static_cast<std::int64_t>(fs::file_size(log));
  const ProgramResult report = Report({log, "--json", "--windows", "0-9,9-11"});
  EXPECT_NE(report.err.find("nhms-report: warning: " + log +
                            ": truncated: the last 10 bytes, "
                            "from byte " +
                            std::to_string(cut - 10) + ", are an event cut off"),
            std::string::npos)
      << report.err;
  ExpectIncompleteRun(report, log);
}

TEST_F(ReportTest, ALogCutOnAnEventBoundaryIsIncompleteWithItsWindowsNotComputed) {
  const std::string log = CutPaperLog("cut_boundary.lcm", 0);
  const ProgramResult report = Report({log, "--json", "--windows", "0-9,9-11"});
  EXPECT_EQ(report.err.find("truncated"), std::string::npos) << report.err;
  ExpectIncompleteRun(report, log);
  ExpectWholeCoveredSpan(Report({log, "--json"}));
  const ProgramResult table = Report({log});
  EXPECT_EQ(table.exit_code(), 0) << table.err;
  EXPECT_NE(table.err.find("is incomplete"), std::string::npos) << table.err;
}

TEST_F(ReportTest, AWholeLogsRunsAreComplete) {
  ASSERT_EQ(PaperRun().exit_code(), 0) << PaperRun().err;
  const ProgramResult report = Report({Path("run.lcm"), "--json"});
  ASSERT_EQ(report.exit_code(), 0) << report.err;
  EXPECT_EQ(report.err, "");
  const nlohmann::json json = nlohmann::json::parse(report.out);
  ASSERT_EQ(json["runs"].size(), 2u);
  for (const auto& run : json["runs"]) {
    EXPECT_EQ(run["complete"], true) << run.dump();
    // Its events are stamped with simulation time: a realtime factor would mean nothing.
    EXPECT_TRUE(run["realtime_factor"].is_null()) << run.dump();
    EXPECT_EQ(run["span_s"], nlohmann::json::array({0.0, 12.0})) << run.dump();
  }
}

TEST_F(ReportTest, ALogWithoutNhmsRunsExitsWith2SayingSo) {
  {
    EventLogWriter log(Path("other.lcm"));
    log.Write("SOMEONE_ELSE", 1, ToSensorMessage(SensorSample{}, 0));
    log.Write("NHMS_SETPOINT", 2, setpoint_t{});
    log.Close();
  }
  ExpectRefused(Report({Path("other.lcm")}), Path("other.lcm"),
                "no nhms closed-loop run in this LCM log (0 messages on NHMS_SENSOR, 0 on "
                "NHMS_CONTROLLER_STATE, 2 events in all)");
  // Read for another experiment's channels, a log of NHMS_ runs holds none.
  {
    EventLogWriter log(Path("nhms.lcm"));
    log.Write("NHMS_SENSOR", 1, ToSensorMessage(SensorSample{}, 0));
    log.Write("NHMS_CONTROLLER_STATE", 2, controller_state_t{});
    log.Close();
  }
  ExpectRefused(Report({Path("nhms.lcm"), "--channel-prefix", "RIG2_"}), Path("nhms.lcm"),
                "0 messages on RIG2_SENSOR");
  // The valve's range comes from the sim's status, not from a model: without one it is unknown.
  ExpectRefused(Report({Path("nhms.lcm")}), Path("nhms.lcm"),
                "has no sim status in the log, so its valve range u_max is unknown");
  {
    EventLogWriter log(Path("nhms.lcm"));
    log.Write("NHMS_SENSOR", 1, ToSensorMessage(SensorSample{}, 0));
    log.Write("NHMS_SIM_STATUS", 2, SimStatusWithUMax(10));
    log.Write("NHMS_CONTROLLER_STATE", 3, controller_state_t{});
    log.Close();
  }
  const ProgramResult nhms = Report({Path("nhms.lcm"), "--json"});
  EXPECT_EQ(nhms.exit_code(), 0) << "the same log has a run on NHMS_: " << nhms.err;
}

}  // namespace
}  // namespace nhms
