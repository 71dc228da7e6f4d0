// The real programs over udpm on this machine: nhms-run --transport lcm against the in-process
// run bit for bit (also with lost packets), nhms-sim giving up on a silent controller, nhms-run
// reporting a dead child and leaving no orphans, each program's smoke run and bad flags.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>

#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

#include "process_table.h"
#include "run_figures.h"
#include "support/background_program.h"
#include "support/loopback_route.h"
#include "support/rig_priority.h"
#include "support/shell_setpoints.h"

namespace nhms {
namespace {

using test::AtRigPriority;
using test::BackgroundProgram;
using test::BinPath;
using test::ChildrenOf;
using test::CountLines;
using test::Describe;
using test::ExpectSameFigures;
using test::ProcessAlive;
using test::ProgramResult;
using test::RunJson;
using test::RunToEnd;
using test::ShellSetpoints;
using test::UdpmUrl;
using namespace std::chrono_literals;

class LcmProgramsTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(test::MulticastRoutedThroughLoopback()); }
};

TEST_F(LcmProgramsTest, TwoProcessesInLockstepGiveTheInProcessFiguresBitForBit) {
  const std::string url = UdpmUrl(7620);
  const nlohmann::json lcm = RunJson({"--transport", "lcm", "--json", "--lcm-url", url});
  const nlohmann::json inproc = RunJson({"--transport", "inproc", "--json"});
  ExpectSameFigures(lcm, inproc, 5);  // casc-lugre, casc, pi, bs2, casc-ff
  EXPECT_EQ(lcm["runs"][0]["controller"], "casc-lugre");
  EXPECT_EQ(lcm["runs"][1]["controller"], "casc");
  EXPECT_EQ(lcm["runs"][2]["controller"], "pi");
  for (const nlohmann::json& run : lcm["runs"]) EXPECT_EQ(run["sim_time_s"].get<double>(), 12.0);
}

TEST_F(LcmProgramsTest, IdealInnerLoopOverLcmGivesTheInProcessFiguresBitForBit) {
  const std::string url = UdpmUrl(7621);
  const std::vector<std::string> run = {"--controller", "casc-lugre", "--ideal-inner-loop",
                                        "--json"};
  std::vector<std::string> lcm_args = run;
  lcm_args.insert(lcm_args.end(), {"--transport", "lcm", "--lcm-url", url});
  std::vector<std::string> inproc_args = run;
  inproc_args.insert(inproc_args.end(), {"--transport", "inproc"});
  const nlohmann::json lcm = RunJson(lcm_args);
  ExpectSameFigures(lcm, RunJson(inproc_args), 1);
  EXPECT_EQ(lcm["runs"][0]["ideal_inner_loop"], true);
}

// --set changes the one key for the run, in process and in both children over LCM alike, and
// the JSON says what was set; setting a key to the file's own value changes nothing.
TEST_F(LcmProgramsTest, SetChangesOneKeyEverywhereAndTheJsonSaysSo) {
  const std::vector<std::string> run = {"--controller", "pi",  "--duration", "1",
                                        "--windows",    "0-1", "--json"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = run;
    args.insert(args.end(), extra.begin(), extra.end());
    return RunJson(args);
  };
  const nlohmann::json file = with({});
  const nlohmann::json same = with({"--set", "pi.kp=400"});  // config/controllers.yaml's kp
  const nlohmann::json off = with({"--set", "pi.kp=0", "--set", "pi.ki=0"});
  EXPECT_EQ(file["set"], nlohmann::json::array());
  EXPECT_EQ(same["set"], nlohmann::json({"pi.kp=400"}));
  EXPECT_EQ(off["set"], nlohmann::json({"pi.kp=0", "pi.ki=0"}));
  ExpectSameFigures(same, file, 1, "inproc", "inproc");
  // No gains, no voltage: the load stays where it started while the reference moves.
  EXPECT_GT(file["runs"][0]["u_max_abs"].get<double>(), 1.0);
  EXPECT_EQ(off["runs"][0]["u_max_abs"].get<double>(), 0.0);
  EXPECT_GT(off["runs"][0]["windows"]["0-1"]["max"].get<double>(), 9e-3) << "r reaches 10 mm";
  const nlohmann::json lcm = with(
      {"--set", "pi.kp=0", "--set", "pi.ki=0", "--transport", "lcm", "--lcm-url", UdpmUrl(7872)});
  ExpectSameFigures(lcm, off, 1);
  EXPECT_EQ(lcm["set"], off["set"]);
}

// Listens on a URL in the test's own thread while a program runs in the background.
class Listener {
 public:
  Listener(const std::string& url, const std::string& prefix)
      : transport_(url),
        channels_(prefix),
        status_(transport_, channels_.sim_status,
                [this](const sim_status_t& s) {
                  if (s.finished) final_status_ = s;
                }),
        sensors_(transport_, channels_.sensor),
        setpoints_(transport_, channels_.setpoint) {
    transport_.SetDropFilter({});
  }
  // Handles messages until the program exits (or `done` holds); returns its result.
  ProgramResult ListenUntilExit(BackgroundProgram& program, std::chrono::milliseconds timeout,
                                const std::function<void()>& each = {}) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!program.Exited() && std::chrono::steady_clock::now() < deadline) {
      transport_.HandleFor(10ms);
      if (each) each();
    }
    transport_.HandleFor(100ms);
    return program.Wait(1s);
  }
  LcmTransport& transport() { return transport_; }
  const std::optional<sim_status_t>& final_status() const { return final_status_; }
  const Subscription<sensor_t>& sensors() const { return sensors_; }
  const Subscription<setpoint_t>& setpoints() const { return setpoints_; }

 private:
  LcmTransport transport_;
  ChannelNames channels_;
  std::optional<sim_status_t> final_status_;
  Subscription<sim_status_t> status_;
  Subscription<sensor_t> sensors_;
  Subscription<setpoint_t> setpoints_;
};

TEST_F(LcmProgramsTest, LockstepRecoversLostPacketsInBothDirections) {
  const std::string url = UdpmUrl(7622);
  const std::string prefix = "LOSS_";
  Listener listener(url, prefix);
  const std::vector<std::string> drop = {
      "NHMS_TEST_DROP_RATE=0.1", "NHMS_TEST_DROP_SEED=11",
      "NHMS_TEST_DROP_CHANNELS=" + prefix + "SENSOR," + prefix + "COMMAND"};
  BackgroundProgram lossy(BinPath("nhms-run"),
                          {"--transport", "lcm", "--controller", "casc-lugre", "--duration", "4",
                           "--json", "--lcm-url", url, "--channel-prefix", prefix},
                          drop);
  const ProgramResult r = listener.ListenUntilExit(lossy, 60s);
  ASSERT_TRUE(r.status.ok()) << Describe(r);
  EXPECT_NE(r.err.find("test hook NHMS_TEST_DROP_RATE=0.1"), std::string::npos) << r.err;

  ASSERT_TRUE(listener.final_status().has_value()) << "the sim's final status did not arrive";
  const sim_status_t& status = *listener.final_status();
  EXPECT_EQ(status.steps, 800);
  EXPECT_GT(status.sensor_repeats, 20) << "with 10 % lost each way, about 19 % of periods repeat";
  EXPECT_EQ(status.sensors_sent, 800 + status.sensor_repeats);
  EXPECT_EQ(status.commands_applied, 800);

  const nlohmann::json lcm = nlohmann::json::parse(r.out, nullptr, false);
  const nlohmann::json inproc =
      RunJson({"--transport", "inproc", "--controller", "casc-lugre", "--duration", "4", "--json"});
  ExpectSameFigures(lcm, inproc, 1);
}

TEST_F(LcmProgramsTest, LockstepSimGivesUpOnASilentController) {
  const ProgramResult r = RunToEnd(
      BinPath("nhms-sim"), {"--mode", "lockstep", "--duration", "1", "--lcm-url", UdpmUrl(7623),
                            "--lockstep-timeout-ms", "5", "--lockstep-retries", "20"});
  EXPECT_EQ(r.status.code, 3) << Describe(r);
  EXPECT_FALSE(r.status.signaled);
  EXPECT_EQ(r.err, "nhms-sim: lockstep: no command for seq 0 at t=0 s after 20 repeats\n");
  EXPECT_GE(r.wall_s, 20 * 0.005);
}

// nhms-run's two children while they run: waits until both are there.
std::vector<pid_t> WaitForChildren(pid_t parent, std::size_t count) {
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  std::vector<pid_t> children;
  while (std::chrono::steady_clock::now() < deadline) {
    children = ChildrenOf(parent);
    if (children.size() == count) return children;
    std::this_thread::sleep_for(10ms);
  }
  return children;
}

std::string CommandLine(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (char& c : text) c = c == '\0' ? ' ' : c;
  return text;
}

bool AllGone(const std::vector<pid_t>& pids, std::chrono::milliseconds within) {
  const auto deadline = std::chrono::steady_clock::now() + within;
  for (;;) {
    bool gone = true;
    for (pid_t pid : pids) gone = gone && !ProcessAlive(pid);
    if (gone) return true;
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(10ms);
  }
}

// A run long enough to act on while it goes (lockstep: 600 s of simulation take about 25 s).
BackgroundProgram LongLcmRun(int port) {
  return BackgroundProgram(BinPath("nhms-run"),
                           {"--transport", "lcm", "--controller", "casc-lugre", "--duration", "600",
                            "--json", "--lcm-url", UdpmUrl(port)});
}

TEST_F(LcmProgramsTest, RunReportsAChildThatDiedAndStopsTheOther) {
  BackgroundProgram run = LongLcmRun(7624);
  const std::vector<pid_t> children = WaitForChildren(run.pid(), 2);
  ASSERT_EQ(children.size(), 2u);
  std::this_thread::sleep_for(300ms);  // the loop is running
  pid_t ctrl = 0;
  for (pid_t pid : children) {
    if (CommandLine(pid).find("nhms-ctrl") != std::string::npos) ctrl = pid;
  }
  ASSERT_NE(ctrl, 0) << CommandLine(children[0]) << " / " << CommandLine(children[1]);
  kill(ctrl, SIGKILL);
  const ProgramResult r = run.Wait(20s);
  EXPECT_EQ(r.status.code, 3) << Describe(r);
  EXPECT_NE(r.err.find("nhms-run: nhms-ctrl (casc-lugre) died: signal 9\n"), std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(AllGone(children, 3s)) << "the sim outlived nhms-run";
}

TEST_F(LcmProgramsTest, CtrlCOnRunStopsBothChildren) {
  BackgroundProgram run = LongLcmRun(7625);
  const std::vector<pid_t> children = WaitForChildren(run.pid(), 2);
  ASSERT_EQ(children.size(), 2u);
  std::this_thread::sleep_for(300ms);
  run.Signal(SIGINT);
  const ProgramResult r = run.Wait(20s);
  EXPECT_EQ(r.status.code, 3) << Describe(r);
  EXPECT_NE(r.err.find("interrupted during the run of casc-lugre"), std::string::npos) << r.err;
  EXPECT_TRUE(AllGone(children, 3s));
}

TEST_F(LcmProgramsTest, RunKilledOutrightLeavesNoOrphans) {
  BackgroundProgram run = LongLcmRun(7626);
  const std::vector<pid_t> children = WaitForChildren(run.pid(), 2);
  ASSERT_EQ(children.size(), 2u);
  run.Signal(SIGKILL);
  run.Wait(5s);
  EXPECT_TRUE(AllGone(children, 5s)) << "the children must stop when nhms-run dies";
}

// --- smoke runs: each program for about a second, and its exit code.

TEST_F(LcmProgramsTest, SimInRealtimeAloneRunsItsDurationAndExitsZero) {
  const std::string url = UdpmUrl(7627);
  Listener listener(url, kDefaultChannelPrefix);
  BackgroundProgram sim(BinPath("nhms-sim"),
                        {"--mode", "realtime", "--duration", "1", "--lcm-url", url});
  const ProgramResult r = listener.ListenUntilExit(sim, 10s);
  EXPECT_TRUE(r.status.ok()) << Describe(r);
  EXPECT_GE(r.wall_s, 1.0);
  ASSERT_TRUE(listener.final_status().has_value());
  EXPECT_EQ(listener.final_status()->steps, 200);
  EXPECT_TRUE(listener.final_status()->watchdog_active) << "no controller: valve centred";
  EXPECT_EQ(listener.final_status()->u_applied, 0.0);
  EXPECT_EQ(listener.final_status()->commands_missing, 200);
  EXPECT_NEAR(listener.final_status()->realtime_factor, 1.0, 0.05) << "paced on the wall clock";
  EXPECT_EQ(listener.sensors().received_count(), 200);
}

TEST_F(LcmProgramsTest, SimAndCtrlInLockstepBothExitZero) {
  const std::string url = UdpmUrl(7628);
  BackgroundProgram ctrl(BinPath("nhms-ctrl"), {"--controller", "pi", "--lcm-url", url});
  const ProgramResult sim =
      RunToEnd(BinPath("nhms-sim"), {"--mode", "lockstep", "--duration", "1", "--lcm-url", url});
  EXPECT_TRUE(sim.status.ok()) << Describe(sim);
  const ProgramResult c = ctrl.Wait(5s);  // leaves on the sim's final status
  EXPECT_TRUE(c.status.ok()) << Describe(c);
  EXPECT_TRUE(c.err.empty()) << c.err;
}

TEST_F(LcmProgramsTest, CtrlAndSimStopCleanlyOnSigterm) {
  const std::string url = UdpmUrl(7629);
  Listener listener(url, kDefaultChannelPrefix);
  BackgroundProgram ctrl(BinPath("nhms-ctrl"), AtRigPriority({"--lcm-url", url}));
  BackgroundProgram sim(BinPath("nhms-sim"),
                        AtRigPriority({"--mode", "realtime", "--lcm-url", url}));
  const auto start = std::chrono::steady_clock::now();
  listener.transport().HandleUntil([&] { return std::chrono::steady_clock::now() - start > 1s; },
                                   2s);
  sim.Signal(SIGTERM);
  const ProgramResult s = listener.ListenUntilExit(sim, 5s);
  EXPECT_TRUE(s.status.ok()) << Describe(s);
  ASSERT_TRUE(listener.final_status().has_value()) << "SIGTERM: the final status, then exit 0";
  EXPECT_GT(listener.final_status()->commands_applied, 100) << "about 200 in its second";
  EXPECT_FALSE(listener.final_status()->watchdog_active);
  const ProgramResult c = ctrl.Wait(5s);  // it saw the final status
  EXPECT_TRUE(c.status.ok()) << Describe(c);

  BackgroundProgram idle_ctrl(BinPath("nhms-ctrl"), {"--lcm-url", url});
  std::this_thread::sleep_for(500ms);
  idle_ctrl.Signal(SIGTERM);
  const ProgramResult idle = idle_ctrl.Wait(5s);
  EXPECT_TRUE(idle.status.ok()) << Describe(idle);
}

// With nothing following setpoints: the setpoint goes out in metres, and nhms-setpoint, having
// waited its second for an answer, exits 3 saying so.
TEST_F(LcmProgramsTest, SetpointPublishesOnePositionInMetresAndSaysWhenNoOneAnswers) {
  const std::string url = UdpmUrl(7630);
  Listener listener(url, "SP_");
  const auto start = std::chrono::steady_clock::now();
  const ProgramResult r =
      RunToEnd(BinPath("nhms-setpoint"), {"12.5", "--lcm-url", url, "--channel-prefix", "SP_"});
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status.code, 3) << Describe(r);
  EXPECT_EQ(r.err,
            "nhms-setpoint: no answer to 12.5 mm (0.0125 m; a bare number is millimetres) "
            "on SP_SETPOINT_ANSWER within 1 s: nothing follows setpoints on " +
                url +
                " with prefix SP_ (start nhms-ctrl --scenario setpoint, or nhms-sim "
                "--scenario setpoint, on the same --lcm-url and --channel-prefix, with the "
                "same key)\n");
  EXPECT_GE(took_s, 1.0);
  EXPECT_LT(took_s, 3.0) << "about a second, and a program start";
  listener.transport().HandleUntil([&] { return listener.setpoints().has_message(); }, 2s);
  ASSERT_EQ(listener.setpoints().received_count(), 1);
  EXPECT_EQ(listener.setpoints().latest().position, 12.5e-3);
  EXPECT_GT(listener.setpoints().latest().utime, 1'600'000'000'000'000);  // wall clock, us
  // Units as typed: mm or m; --wait bounds the wait.
  EXPECT_EQ(RunToEnd(BinPath("nhms-setpoint"),
                     {"-3.25mm", "--lcm-url", url, "--channel-prefix", "SP_", "--wait", "0.1"})
                .status.code,
            3);
  listener.transport().HandleUntil([&] { return listener.setpoints().received_count() == 2; }, 2s);
  EXPECT_EQ(listener.setpoints().latest().position, -3.25e-3);
  EXPECT_EQ(RunToEnd(BinPath("nhms-setpoint"),
                     {"0.007m", "--lcm-url", url, "--channel-prefix", "SP_", "--wait", "0.1"})
                .status.code,
            3);
  listener.transport().HandleUntil([&] { return listener.setpoints().received_count() == 3; }, 2s);
  EXPECT_EQ(listener.setpoints().latest().position, 0.007);
}

// The lines in `text` (stdout of a program), in order.
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool StartsWith(const std::string& text, const std::string& start) {
  return text.rfind(start, 0) == 0;
}

// A person at a terminal sees what each program is and does: a start line, that it waits for
// its peer (again after 3 s), the pair made and lost; --quiet says nothing.
TEST_F(LcmProgramsTest, SimAndCtrlSayWhatTheyAreAndWhenThePairIsMadeAndLost) {
  const std::string url = UdpmUrl(7871);
  BackgroundProgram quiet(BinPath("nhms-ctrl"), {"--lcm-url", url, "--quiet"});
  BackgroundProgram ctrl(BinPath("nhms-ctrl"), {"--controller", "pi", "--lcm-url", url});
  std::this_thread::sleep_for(3500ms);  // one reminder
  quiet.Signal(SIGTERM);
  const ProgramResult q = quiet.Wait(5s);
  EXPECT_TRUE(q.status.ok()) << Describe(q);
  EXPECT_EQ(q.out, "");
  BackgroundProgram sim(BinPath("nhms-sim"),
                        {"--mode", "realtime", "--duration", "60", "--lcm-url", url});
  std::this_thread::sleep_for(1500ms);  // paired
  ctrl.Signal(SIGTERM);
  const ProgramResult c = ctrl.Wait(5s);
  std::this_thread::sleep_for(500ms);  // the sim's watchdog lets it go
  sim.Signal(SIGTERM);
  const ProgramResult s = sim.Wait(5s);
  EXPECT_TRUE(c.status.ok()) << Describe(c);
  EXPECT_TRUE(s.status.ok()) << Describe(s);

  // What a loaded machine may add: another reminder before the sim came, a pair lost and made
  // again when the realtime sim missed its watchdog.
  const std::vector<std::string> ctrl_lines = Lines(c.out);
  ASSERT_GE(ctrl_lines.size(), 4u) << c.out;
  EXPECT_TRUE(StartsWith(ctrl_lines[0], "nhms-ctrl: pi on " + url +
                                            ", channels NHMS_*, scenario "
                                            "paper, period 0.005 s (200 Hz), config "))
      << ctrl_lines[0];
  EXPECT_NE(ctrl_lines[0].find(", pid " + std::to_string(ctrl.pid()) + ", session "),
            std::string::npos)
      << ctrl_lines[0];
  EXPECT_EQ(ctrl_lines[1], "nhms-ctrl: waiting for a sim on NHMS_SENSOR (" + url + ")");
  EXPECT_EQ(ctrl_lines[2], "nhms-ctrl: still waiting for a sim on NHMS_SENSOR (" + url + ") (3 s)");
  EXPECT_TRUE(StartsWith(ctrl_lines.back(), "nhms-ctrl: paired with the sim (pid " +
                                                std::to_string(sim.pid()) + ", session "))
      << c.out;

  const std::vector<std::string> sim_lines = Lines(s.out);
  ASSERT_GE(sim_lines.size(), 5u) << s.out;
  EXPECT_TRUE(StartsWith(sim_lines[0], "nhms-sim: realtime on " + url +
                                           ", channels NHMS_*, "
                                           "model "))
      << sim_lines[0];
  EXPECT_NE(sim_lines[0].find("models/nhms.xml, period 0.005 s (200 Hz), 60 s simulated, pid " +
                              std::to_string(sim.pid())),
            std::string::npos)
      << sim_lines[0];
  EXPECT_EQ(sim_lines[1], "nhms-sim: waiting for a controller on NHMS_COMMAND (" + url + ")");
  const std::string ctrl_session = "(pid " + std::to_string(ctrl.pid()) + ", session ";
  EXPECT_TRUE(StartsWith(sim_lines[2], "nhms-sim: paired with the controller " + ctrl_session))
      << sim_lines[2];
  EXPECT_TRUE(
      StartsWith(sim_lines[sim_lines.size() - 2], "nhms-sim: lost the controller " + ctrl_session))
      << s.out;
  EXPECT_EQ(sim_lines.back(), "nhms-sim: waiting for a controller on NHMS_COMMAND (" + url + ")");
}

// A user moving the load from a shell: realtime sim, setpoint controller, nhms-setpoint.
TEST_F(LcmProgramsTest, ALoadFollowsASetpointFromTheShell) {
  const std::string url = UdpmUrl(7631);
  Listener listener(url, kDefaultChannelPrefix);
  Subscription<plant_state_t> plant(listener.transport(), ChannelNames().plant_state);
  BackgroundProgram ctrl(BinPath("nhms-ctrl"),
                         AtRigPriority({"--scenario", "setpoint", "--lcm-url", url}));
  BackgroundProgram sim(BinPath("nhms-sim"),
                        AtRigPriority({"--mode", "realtime", "--realtime-factor", "4", "--duration",
                                       "60", "--lcm-url", url}));
  ShellSetpoints shell(url, {{{"5"}, 2.5}}, 0.5);
  const ProgramResult s = listener.ListenUntilExit(sim, 20s, [&] {
    if (plant.has_message() &&
        shell.Advance(plant.latest().t, listener.setpoints().received_count()) && !sim.Exited()) {
      sim.Signal(SIGTERM);
    }
  });
  EXPECT_TRUE(s.status.ok()) << Describe(s);
  ASSERT_EQ(shell.steps_seen(), 1u);
  EXPECT_GE(plant.latest().t, shell.seen_at(0) + 2.5);
  EXPECT_NEAR(plant.latest().y, 5e-3, 0.2e-3) << "the load went to 5 mm";
  EXPECT_TRUE(ctrl.Wait(5s).status.ok());
}

// Issue 9's rig sequence on the wall clock, as a user types it: 5, 45, then 5 mm again, 2 s
// apart. Before the projection casc-lugre oscillated by +-16 mm after it and never settled.
TEST_F(LcmProgramsTest, TheRigSequenceSettlesWithCascLugre) {
  const std::string url = UdpmUrl(7637);
  Listener listener(url, kDefaultChannelPrefix);
  Subscription<plant_state_t> plant(listener.transport(), ChannelNames().plant_state);
  BackgroundProgram ctrl(
      BinPath("nhms-ctrl"),
      AtRigPriority({"--controller", "casc-lugre", "--scenario", "setpoint", "--lcm-url", url}));
  BackgroundProgram sim(BinPath("nhms-sim"), AtRigPriority({"--mode", "realtime", "--duration",
                                                            "60", "--lcm-url", url}));
  ShellSetpoints shell(url, {{{"5"}, 2.0}, {{"45"}, 2.0}, {{"5"}, 2.5}}, 0.5);
  double worst_last_second = 0;  // m, max |y - 5 mm| over the last second
  int watched = 0;               // plant states in it
  const ProgramResult s = listener.ListenUntilExit(sim, 30s, [&] {
    if (!plant.has_message() || sim.Exited()) return;
    const plant_state_t& p = plant.latest();
    if (shell.Advance(p.t, listener.setpoints().received_count())) {
      sim.Signal(SIGTERM);
    } else if (shell.steps_seen() == 3 && p.t >= shell.seen_at(2) + 1.5) {
      worst_last_second = std::max(worst_last_second, std::fabs(p.y - 5e-3));
      ++watched;
    }
  });
  EXPECT_TRUE(s.status.ok()) << Describe(s);
  ASSERT_EQ(shell.steps_seen(), 3u);
  EXPECT_GE(plant.latest().t, shell.seen_at(2) + 2.5);
  EXPECT_GE(watched, 50) << "the last second was watched (the test handles every 10 ms)";
  EXPECT_LE(worst_last_second, 0.1e-3) << "settled at 5 mm within 0.1 mm";
  EXPECT_TRUE(ctrl.Wait(5s).status.ok());
}

TEST_F(LcmProgramsTest, CtrlRefusesASimAtAnotherRate) {
  const std::string url = UdpmUrl(7636);
  BackgroundProgram ctrl(BinPath("nhms-ctrl"), {"--lcm-url", url});
  const ProgramResult sim = RunToEnd(
      BinPath("nhms-sim"), {"--mode", "lockstep", "--rate", "100", "--duration", "1", "--lcm-url",
                            url, "--lockstep-timeout-ms", "5", "--lockstep-retries", "100"});
  const ProgramResult c = ctrl.Wait(5s);
  EXPECT_EQ(c.status.code, 2) << Describe(c);
  EXPECT_EQ(c.err,
            "nhms-ctrl: the sim on NHMS_SIM_STATUS runs a control period of 0.01 s but the "
            "controller's is 0.005 s (control_period): run nhms-sim with --period "
            "0.005\n");
  EXPECT_EQ(sim.status.code, 3) << "its controller left: " << Describe(sim);
}

// --- bad input: exit 2 and one line naming the problem.

struct BadInvocation {
  std::string program;
  std::vector<std::string> args;
  std::string says;  // part of the one line
};

// As ctest lists it: the command line.
void PrintTo(const BadInvocation& bad, std::ostream* out) {
  *out << bad.program;
  for (const std::string& arg : bad.args) *out << " " << arg;
}

class BadInputTest : public LcmProgramsTest, public ::testing::WithParamInterface<BadInvocation> {};

TEST_P(BadInputTest, ExitsTwoWithOneLine) {
  const BadInvocation& bad = GetParam();
  const ProgramResult r = RunToEnd(BinPath(bad.program), bad.args, {}, 20s);
  EXPECT_EQ(r.status.code, 2) << Describe(r);
  EXPECT_FALSE(r.status.signaled);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind(bad.program + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(bad.says), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Programs, BadInputTest,
    ::testing::Values(
        BadInvocation{"nhms-sim", {"--no-such-flag"}, "no-such-flag"},
        BadInvocation{"nhms-sim",
                      {"--mode", "lockstep", "--lockstep-timeout-ms", "0"},
                      "--lockstep-timeout-ms"},
        BadInvocation{"nhms-sim", {"--mode", "realtime", "--watchdog-ms", "0"}, "--watchdog-ms"},
        BadInvocation{
            "nhms-sim",
            {"--mode", "lockstep", "--rate", "300", "--lcm-url", "udpm://239.255.76.67:7632?ttl=0"},
            "not a whole number of the model's MuJoCo timesteps"},
        BadInvocation{"nhms-sim",
                      {"--mode", "lockstep", "--lcm-url", "udpm://239.255.76.67:7633?ttl=1"},
                      "ttl=1"},
        BadInvocation{"nhms-sim", {"--period", "0.005", "--rate", "200"}, "--period"},
        BadInvocation{"nhms-sim", {"--period", "-0.005"}, "--period"},
        BadInvocation{"nhms-sim",
                      {"--mode", "lockstep", "--period", "0.00333", "--lcm-url",
                       "udpm://239.255.76.67:7634?ttl=0"},
                      "not a whole number of the model's MuJoCo timesteps"},
        BadInvocation{"nhms-ctrl", {"--no-such-flag"}, "no-such-flag"},
        BadInvocation{"nhms-ctrl", {"--controller", "fuzzy"}, "fuzzy"},
        BadInvocation{"nhms-ctrl", {"--scenario", "moon"}, "moon"},
        BadInvocation{"nhms-ctrl",
                      {"--config", "/nonexistent/controllers.yaml"},
                      "/nonexistent/controllers.yaml"},
        BadInvocation{"nhms-ctrl", {"--channel-prefix", "no-dashes"}, "no-dashes"},
        BadInvocation{"nhms-setpoint", {}, "POSITION"},
        BadInvocation{"nhms-setpoint", {"nan"}, "not finite"},
        BadInvocation{"nhms-setpoint", {"inf"}, "not finite"},
        BadInvocation{"nhms-setpoint",
                      {"5cm"},
                      "not a number with a unit (e.g. 5mm, 0.005m; a "
                      "bare number is millimetres)"},
        BadInvocation{"nhms-setpoint", {"mm"}, "not a number with a unit"},
        BadInvocation{"nhms-setpoint", {"0x10"}, "not a number with a unit"},
        BadInvocation{"nhms-setpoint", {"5", "--wait", "0"}, "--wait"},
        BadInvocation{"nhms-ctrl",
                      {"--set", "pi.k_p=500"},
                      "--set pi.k_p=500: key 'pi.k_p' is "
                      "not a key of"},
        BadInvocation{"nhms-ctrl", {"--set", "pi.kp=fast"}, "key 'pi.kp' must be a number"},
        BadInvocation{"nhms-run",
                      {"--controller", "pi", "--set", "pi.k_p=500"},
                      "--set pi.k_p=500: key 'pi.k_p' is not a key of"},
        BadInvocation{"nhms-run",
                      {"--transport", "lcm", "--set", "control_period=abc"},
                      "key 'control_period' must be a number (got 'abc')"},
        BadInvocation{"nhms-sim",
                      {"--mode", "lockstep", "--set", "pi.k_p=500"},
                      "--set pi.k_p=500: key 'pi.k_p'"},
        BadInvocation{"nhms-setpoint",
                      {"5", "--lcm-url", "udpm://10.1.2.3:7634?ttl=0"},
                      "not a multicast group"},
        BadInvocation{"nhms-run",
                      {"--transport", "lcm", "--lcm-url", "udpm://239.255.76.67:7635?ttl=1"},
                      "ttl=1"},
        BadInvocation{"nhms-run", {"--transport", "lcm", "--channel-prefix", "a.b"}, "a.b"},
        BadInvocation{"nhms-run", {"--transport", "carrier-pigeon"}, "carrier-pigeon"}),
    [](const auto& info) {
      return std::to_string(info.index) + "_" + [&] {
        std::string name = info.param.program;
        for (char& c : name) c = c == '-' ? '_' : c;
        return name;
      }();
    });

}  // namespace
}  // namespace nhms

namespace nhms {
namespace {

TEST(NhmsRunCountOps, PrintsTheCountsInTheTextOutputToo) {
  // Issue 19, item 7: without --json the counts were nowhere.
  const ProgramResult run =
      RunToEnd(BinPath("nhms-run"), {"--controller", "pi", "--duration", "1", "--count-ops"});
  ASSERT_EQ(run.exit_code(), 0) << Describe(run);
  const std::size_t at = run.out.find("pi          ops per update: ");
  ASSERT_NE(at, std::string::npos) << run.out;
  EXPECT_NE(run.out.find(" mul/div, ", at), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(" functions\n", at), std::string::npos) << run.out;
  const ProgramResult plain =
      RunToEnd(BinPath("nhms-run"), {"--controller", "pi", "--duration", "1"});
  EXPECT_EQ(plain.out.find("ops per update"), std::string::npos) << plain.out;
}

TEST(NhmsRunCountOps, PutsTheAveragedCountsInTheJsonAndLeavesTheFiguresAlone) {
  const nlohmann::json counted =
      RunJson({"--controller", "casc", "--controller", "bs2", "--count-ops", "--json"});
  const nlohmann::json plain = RunJson({"--controller", "casc", "--controller", "bs2", "--json"});
  ASSERT_EQ(counted["runs"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const nlohmann::json& ops = counted["runs"][i]["ops_per_update"];
    EXPECT_GT(ops["mul_div"].get<double>(), 10) << i;
    EXPECT_GT(ops["add_sub"].get<double>(), 10) << i;
    EXPECT_GE(ops["functions"].get<double>(), 1) << i;
    EXPECT_FALSE(plain["runs"][i].contains("ops_per_update"));
    EXPECT_EQ(counted["runs"][i]["windows"], plain["runs"][i]["windows"]) << i;
  }
  // bs2's law is several times casc's arithmetic, casc's pressure-gain estimator included.
  EXPECT_GT(counted["runs"][1]["ops_per_update"]["mul_div"].get<double>(),
            5 * counted["runs"][0]["ops_per_update"]["mul_div"].get<double>());
  const ProgramResult over_lcm =
      RunToEnd(BinPath("nhms-run"), {"--count-ops", "--transport", "lcm", "--json"});
  EXPECT_EQ(over_lcm.exit_code(), 2) << Describe(over_lcm);
  EXPECT_NE(over_lcm.err.find("--count-ops"), std::string::npos) << over_lcm.err;
}

}  // namespace
}  // namespace nhms
