// The monitor tools on real two-process runs over udpm, each test on its own port: a lockstep
// run recorded by the stock lcm-logger gives nhms-report the run's own figures; the stock
// lcm-logplayer replays nhms-run's log into lcm-logger without loss; nhms-spy reports the rates a
// realtime nhms-sim and nhms-ctrl really publish.
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

#include "spy_output.h"
#include "support/background_program.h"
#include "support/loopback_route.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using test::BackgroundProgram;
using test::BinPath;
using test::ProgramResult;
using test::ReadFile;
using test::RunToEnd;
using test::UdpmUrl;

class LcmMonitorTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(test::MulticastRoutedThroughLoopback()); }
  std::string Path(const std::string& name) const { return dir_.Path(name); }

  test::TempDir dir_;
};

// The CPUs this process may run on.
std::vector<int> AllowedCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
  }
  return cpus;
}

// lcm-logger 1.3.1 has three threads: LCM's receive thread queues each message for the main
// thread, which hands it to the write thread. The queue holds 31 messages, a few ms of a lockstep
// run: a main thread that waits longer for a CPU loses messages. So the logger gets a CPU of its
// own, where the kernel keeps what arrives while that CPU is away (a virtual CPU can be), and as
// root (CI) runs SCHED_FIFO, its main thread above the others so that it takes each message
// as it comes: how a user would record a fast rig on a busy machine.
class StockLogger {
 public:
  StockLogger(const std::string& url, const std::string& path)
      : path_(path),
        cpus_(AllowedCpus()),
        logger_(geteuid() == 0 ? "/usr/bin/chrt" : LCM_LOGGER_PROGRAM, LoggerArgs(url, path)),
        probe_(url) {
    probe_.SetDropFilter({});
  }
  // Until the logger has written a probe message: it is subscribed and has all its threads.
  // Then their CPU and priorities. False after `timeout`.
  bool WaitUntilRecording(std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline && !logger_.Exited()) {
      probe_.Publish("NHMS_TEST_PROBE", setpoint_t{});
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      std::error_code error;
      if (fs::file_size(path_, error) > 0 && !error) return PlaceThreads();
    }
    return false;
  }
  // The program and arguments that run `program` on the CPUs the logger leaves free (all on a
  // machine with one).
  std::pair<std::string, std::vector<std::string>> Elsewhere(
      const std::string& program, const std::vector<std::string>& args) const {
    if (cpus_.size() < 2) return {program, args};
    std::string others;
    for (std::size_t i = 1; i < cpus_.size(); ++i) {
      others += (others.empty() ? "" : ",") + std::to_string(cpus_[i]);
    }
    std::vector<std::string> taskset_args{"-c", others, program};
    taskset_args.insert(taskset_args.end(), args.begin(), args.end());
    return {"/usr/bin/taskset", taskset_args};
  }
  // Once a probe published now is in the file, so is every message sent before it (one loopback
  // socket receives in order); then SIGTERM: lcm-logger writes what it has and exits with 0
  // (SIGKILL after 2 s; the destructor kills it if a test fails before).
  ProgramResult Stop() {
    probe_.Publish(kEndProbe, setpoint_t{});
    const auto deadline = Clock::now() + std::chrono::seconds(5);
    while (Clock::now() < deadline && !logger_.Exited() &&
           ReadFile(path_).find(kEndProbe) == std::string::npos) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    logger_.Signal(SIGTERM);
    return logger_.Wait(std::chrono::seconds(2));
  }
  std::string Stderr() const { return logger_.Stderr(); }

 private:
  static constexpr const char* kEndProbe = "NHMS_TEST_PROBE_END";

  static std::vector<std::string> LoggerArgs(const std::string& url, const std::string& path) {
    std::vector<std::string> args{"-q", "-f", "--flush-interval=10", "--lcm-url", url, path};
    if (geteuid() == 0) args.insert(args.begin(), {"-f", "1", LCM_LOGGER_PROGRAM});
    return args;
  }

  // Every thread of the logger on the first allowed CPU; as root its main thread (whose id is
  // the process's) one SCHED_FIFO priority above the others.
  bool PlaceThreads() const {
    const pid_t pid = logger_.pid();
    for (const auto& task : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
      const pid_t tid = std::stoi(task.path().filename().string());
      if (cpus_.size() >= 2) {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(cpus_.front(), &set);
        if (sched_setaffinity(tid, sizeof set, &set) != 0) {
          ADD_FAILURE() << "lcm-logger thread " << tid << ": " << std::strerror(errno);
          return false;
        }
      }
      if (geteuid() == 0 && tid == pid) {
        sched_param above{};
        above.sched_priority = 2;
        if (sched_setscheduler(tid, SCHED_FIFO, &above) != 0) {
          ADD_FAILURE() << "lcm-logger main thread: " << std::strerror(errno);
          return false;
        }
      }
    }
    return true;
  }

  std::string path_;
  std::vector<int> cpus_;
  BackgroundProgram logger_;
  LcmTransport probe_;
};

void ExpectSameFigures(const nlohmann::json& run, const nlohmann::json& report) {
  ASSERT_EQ(run["runs"].size(), report["runs"].size()) << report.dump();
  for (std::size_t i = 0; i < run["runs"].size(); ++i) {
    EXPECT_EQ(report["runs"][i]["transport"], "log");
    for (const char* key : {"controller", "ideal_inner_loop", "windows", "u_max_abs",
                            "saturated_share", "stable", "sim_time_s"}) {
      EXPECT_EQ(run["runs"][i][key], report["runs"][i][key]) << key << ":\n"
                                                             << run.dump() << "\n"
                                                             << report.dump();
    }
  }
}

TEST_F(LcmMonitorTest, ALockstepRunRecordedByTheStockLoggerGivesTheRunsOwnFigures) {
  const std::string url = UdpmUrl(7662);
  StockLogger logger(url, Path("stock.lcm"));
  ASSERT_TRUE(logger.WaitUntilRecording(std::chrono::seconds(5))) << logger.Stderr();
  const auto [program, args] =
      logger.Elsewhere(BinPath("nhms-run"), {"--transport", "lcm", "--lcm-url", url, "--controller",
                                             "casc-lugre", "--json", "--log", Path("own.lcm")});
  const ProgramResult run = RunToEnd(program, args);
  const ProgramResult logged = logger.Stop();
  ASSERT_EQ(logged.exit_code(), 0) << logged.err;
  ASSERT_EQ(run.exit_code(), 0) << run.err;
  const nlohmann::json figures = nlohmann::json::parse(run.out);
  ASSERT_EQ(figures["runs"][0]["transport"], "lcm");
  ASSERT_EQ(figures["runs"][0]["sim_time_s"], 12.0);

  for (const char* log : {"stock.lcm", "own.lcm"}) {
    SCOPED_TRACE(log);
    const ProgramResult report = RunToEnd(BinPath("nhms-report"), {Path(log), "--json"});
    ASSERT_EQ(report.exit_code(), 0) << report.err;
    EXPECT_EQ(report.err, "") << "the log misses messages";
    ExpectSameFigures(figures, nlohmann::json::parse(report.out));
  }
}

TEST_F(LcmMonitorTest, TheStockLogplayerReplaysNhmsRunsLogIntoTheStockLoggerWithoutLoss) {
  const ProgramResult run =
      RunToEnd(BinPath("nhms-run"),
               {"--controller", "casc", "--duration", "1", "--json", "--log", Path("inproc.lcm")});
  ASSERT_EQ(run.exit_code(), 0) << run.err;
  const std::string url = UdpmUrl(7663);
  StockLogger logger(url, Path("replayed.lcm"));
  ASSERT_TRUE(logger.WaitUntilRecording(std::chrono::seconds(5))) << logger.Stderr();
  // The log's clock is simulation time: 1 s of it, replayed at twice the speed.
  const auto [program, args] =
      logger.Elsewhere(LCM_LOGPLAYER_PROGRAM, {"-s", "2", "--lcm-url", url, Path("inproc.lcm")});
  const ProgramResult play = RunToEnd(program, args);
  const ProgramResult logged = logger.Stop();
  ASSERT_EQ(logged.exit_code(), 0) << logged.err;
  ASSERT_EQ(play.exit_code(), 0) << play.err;

  const ProgramResult original = RunToEnd(BinPath("nhms-report"), {Path("inproc.lcm")});
  const ProgramResult replayed = RunToEnd(BinPath("nhms-report"), {Path("replayed.lcm")});
  ASSERT_EQ(replayed.exit_code(), 0) << replayed.err;
  // The same 200 periods of every channel, the probe messages aside.
  EXPECT_NE(original.out.find("1 run(s); 200 sensor and 200 controller-state messages (0 "
                              "repeats), 0 unpaired"),
            std::string::npos)
      << original.out;
  EXPECT_NE(replayed.out.find("1 run(s); 200 sensor and 200 controller-state messages (0 "
                              "repeats), 0 unpaired"),
            std::string::npos)
      << replayed.out;
  const ProgramResult figures = RunToEnd(BinPath("nhms-report"), {Path("replayed.lcm"), "--json"});
  ExpectSameFigures(nlohmann::json::parse(run.out), nlohmann::json::parse(figures.out));
}

// What the realtime sim publishes, measured from its own status messages: their rate, and its
// sensor rate from the sensors it says it sent between them.
struct SimRates {
  double status_hz = 0;
  double sensor_hz = 0;
};

TEST_F(LcmMonitorTest, TheSpyReportsTheRatesARealtimeRunPublishes) {
  const std::string url = UdpmUrl(7661);
  LcmTransport transport(url);
  transport.SetDropFilter({});
  const ChannelNames channels;
  std::vector<std::pair<std::int64_t, std::int64_t>> statuses;  // receive utime, sensors sent
  bool spying = false;
  Subscription<sim_status_t> status(transport, channels.sim_status, [&](const sim_status_t& s) {
    if (spying) statuses.emplace_back(status.latest_receive_utime(), s.sensors_sent);
  });

  BackgroundProgram ctrl(BinPath("nhms-ctrl"), {"--lcm-url", url, "--scenario", "setpoint"});
  BackgroundProgram sim(BinPath("nhms-sim"),
                        {"--lcm-url", url, "--mode", "realtime", "--duration", "4"});
  constexpr double kSetpointHz = 10;  // published by this test
  const auto start = Clock::now();
  std::unique_ptr<BackgroundProgram> spy;
  long k = 0;
  for (auto next = start; !sim.Exited() && Clock::now() - start < std::chrono::seconds(8);
       next += std::chrono::milliseconds(100), ++k) {
    setpoint_t setpoint{};
    setpoint.position = (k / 10) % 2 == 0 ? 0.0 : 0.01;  // m, a square wave of 2 s
    transport.Publish(channels.setpoint, setpoint);
    if (!spy && Clock::now() - start > std::chrono::milliseconds(800)) {
      const std::vector<std::string> args = {"--lcm-url", url,         "--duration",
                                             "2",         "--channel", "NHMS_SENSOR"};
      spy = std::make_unique<BackgroundProgram>(BinPath("nhms-spy"), args);
    }
    spying = spy && !spy->Exited();
    const auto period_end = next + std::chrono::milliseconds(100);
    while (Clock::now() < period_end) {
      transport.HandleFor(std::chrono::ceil<std::chrono::milliseconds>(period_end - Clock::now()));
    }
  }
  const double loop_s = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_TRUE(spy);
  const ProgramResult spied = spy->Wait(std::chrono::seconds(5));
  ASSERT_EQ(spied.exit_code(), 0) << spied.err;
  const ProgramResult simulated = sim.Wait(std::chrono::seconds(5));
  EXPECT_EQ(simulated.exit_code(), 0) << simulated.err;
  const ProgramResult controlled = ctrl.Wait(std::chrono::seconds(5));
  EXPECT_EQ(controlled.exit_code(), 0) << controlled.err;

  ASSERT_GE(statuses.size(), 20u) << "the sim's status while the spy ran";
  const double span_s = (statuses.back().first - statuses.front().first) * 1e-6;
  SimRates sim_rates;
  sim_rates.status_hz = (statuses.size() - 1) / span_s;
  sim_rates.sensor_hz = (statuses.back().second - statuses.front().second) / span_s;
  // The sim keeps its own promise: 200 Hz, a status every 10 periods.
  EXPECT_NEAR(sim_rates.sensor_hz, 200, 10);
  EXPECT_NEAR(sim_rates.status_hz, 20, 1);

  const std::string& out = spied.out;
  const auto rows = test::ParseSpyTable(out);
  const std::map<std::string, double> expected = {
      {channels.sensor, sim_rates.sensor_hz},     {channels.plant_state, sim_rates.sensor_hz},
      {channels.command, sim_rates.sensor_hz},    {channels.controller_state, sim_rates.sensor_hz},
      {channels.sim_status, sim_rates.status_hz}, {channels.setpoint, kSetpointHz},
      {channels.reference, sim_rates.sensor_hz}};  // nhms-ctrl owns the scenario, one per answer
  EXPECT_EQ(rows.size(), expected.size()) << out;
  for (const auto& [channel, hz] : expected) {
    ASSERT_EQ(rows.count(channel), 1u) << channel << " missing:\n" << out;
    EXPECT_NEAR(rows.at(channel).rate_hz, hz, 0.05 * hz) << channel << "\n" << out;
    EXPECT_EQ(rows.at(channel).undecodable, 0) << channel << "\n" << out;
  }
  EXPECT_NE(out.find("NHMS_SENSOR (nhms.sensor_t), latest message:"), std::string::npos) << out;
  std::printf("measured: sim sensor %.2f Hz, status %.2f Hz, sim ran %.2f s; spy:\n%s",
              sim_rates.sensor_hz, sim_rates.status_hz, loop_s, out.c_str());
}

}  // namespace
}  // namespace nhms
