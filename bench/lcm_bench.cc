// nhms-bench-lcm: what the LCM loop costs and how well it keeps time (a timing program, not a
// test; issue 4). Two measurements in one run:
//   1. real-time factor of the paper scenario in lockstep over LCM (nhms-run --transport lcm's
//      path: two child processes) beside the in-process closed loop, per controller, and the
//      same over LCM with --insecure (no MAC);
//   2. nhms-sim --mode realtime with nhms-ctrl for --seconds: the period jitter of the sensor
//      messages and the command latency (sensor message -> its command), both as a third
//      process on the same URL receives them (LCM's receive timestamps), and the share of periods
//      the sim simulated without their command and its watchdog trips (its own status counts).
//      --realtime-only skips part 1; --realtime-priority N runs both programs under SCHED_FIFO
//      at N and this monitor at N - 1, below them but above the load, so that under two busy
//      loops its own receive thread does not fall behind and drop messages from its socket
//      (scripts/realtime-bench runs it with and without priority and load).
// Runs nhms-sim and nhms-ctrl from its own directory (build/bin).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/core/project_files.h"
#include "nhms/core/stop_signal.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/experiment/lcm_experiment.h"
#include "nhms/nodes/realtime_priority.h"
#include "nhms/plant/plant.h"
#include "nhms/process/child_process.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/subscription.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::vector<std::string> controllers{"casc-lugre", "casc", "pi"};
  int repeats = 3;
  double seconds = 10;
  bool realtime_only = false;
  int realtime_priority = 0;
  std::string lcm_url = "udpm://239.255.76.67:7670?ttl=0";  // a port of its own
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return 0.0;
  return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * v.size())) - 1)];
}

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// The machine's load while measuring: timings on a shared machine mean little without it.
std::string LoadAverage() {
  std::FILE* file = std::fopen("/proc/loadavg", "r");
  if (file == nullptr) return "?";
  char text[64] = {};
  const bool read = std::fgets(text, sizeof text, file) != nullptr;
  std::fclose(file);
  std::string load = read ? text : "?";
  return load.substr(0, load.find(' ', load.find(' ', load.find(' ') + 1) + 1));
}

void LockstepBesideInProcess(const Options& options) {
  const std::string model = nhms::ProjectFile("models/nhms.xml");
  const nhms::ControllerConfig config =
      nhms::LoadControllerConfig(nhms::DefaultControllerConfigPath());
  const auto plant = nhms::Plant::FromFile(model);
  constexpr double kDuration = 12;  // the paper scenario
  std::printf("load average %s\n", LoadAverage().c_str());
  std::printf("real-time factor, paper scenario (%.0f s simulated), median of %d runs\n", kDuration,
              options.repeats);
  std::printf("  %-11s %12s %12s %14s %14s %14s\n", "controller", "inproc", "lcm loop",
              "lcm process", "lcm/inproc", "insecure loop");
  for (const std::string& name : options.controllers) {
    std::vector<double> inproc, lcm_loop, lcm_total, insecure_loop;
    for (int r = 0; r < options.repeats; ++r) {
      const auto node = nhms::MakeControlNode(name, "paper", config);
      nhms::ClosedLoopOptions loop;
      loop.duration_s = kDuration;
      inproc.push_back(kDuration / nhms::RunClosedLoop(*plant, *node, loop).wall_time_s);

      nhms::LcmExperimentOptions lcm;
      lcm.lcm_url = options.lcm_url;
      lcm.duration_s = kDuration;
      lcm.period_s = config.period;
      lcm.model_path = model;
      lcm.stop_requested = nhms::StopRequested;
      const auto start = Clock::now();
      const nhms::LcmRun run = nhms::RunLcmExperiment(name, lcm);
      lcm_total.push_back(kDuration / Seconds(Clock::now() - start));
      lcm_loop.push_back(kDuration / run.trace.wall_time_s);
      lcm.insecure = true;  // the same run unsigned: what the MACs cost a whole run
      insecure_loop.push_back(kDuration / nhms::RunLcmExperiment(name, lcm).trace.wall_time_s);
    }
    std::printf("  %-11s %11.1fx %11.1fx %13.1fx %13.2f %13.1fx\n", name.c_str(), Median(inproc),
                Median(lcm_loop), Median(lcm_total), Median(lcm_loop) / Median(inproc),
                Median(insecure_loop));
  }
  std::printf(
      "  (lcm loop: first sensor to last controller state as received; lcm process: also\n"
      "   starting and stopping nhms-sim and nhms-ctrl; insecure loop: the lcm loop with\n"
      "   --insecure, no message signed or checked)\n\n");
}

void RealtimeJitterAndLatency(const Options& options) {
  const std::string sim_program = nhms::ProgramBesideThisOne("nhms-sim");
  const std::string ctrl_program = nhms::ProgramBesideThisOne("nhms-ctrl");
  if (options.realtime_priority > 1) nhms::EnterRealtimePriority(options.realtime_priority - 1);
  nhms::LcmTransport transport(options.lcm_url);
  const nhms::ChannelNames channels;
  std::map<std::int64_t, std::int64_t> sensor_utime;  // seq -> receive time, us
  std::vector<double> periods_ms, latencies_ms;
  std::int64_t previous = 0;
  nhms::Subscription<nhms::sensor_t> sensors(
      transport, channels.sensor, [&](const nhms::sensor_t& m) {
        const std::int64_t now = sensors.latest_receive_utime();
        if (previous != 0) periods_ms.push_back((now - previous) * 1e-3);
        previous = now;
        sensor_utime[m.seq] = now;
      });
  nhms::Subscription<nhms::command_t> commands(
      transport, channels.command, [&](const nhms::command_t& m) {
        const auto sent = sensor_utime.find(m.seq);
        if (sent != sensor_utime.end()) {
          latencies_ms.push_back((commands.latest_receive_utime() - sent->second) * 1e-3);
          sensor_utime.erase(sensor_utime.begin(), std::next(sent));
        }
      });

  std::optional<nhms::sim_status_t> first_status, last_status;
  bool measuring = false;
  nhms::Subscription<nhms::sim_status_t> status(transport, channels.sim_status,
                                                [&](const nhms::sim_status_t& m) {
                                                  if (!measuring) return;
                                                  if (!first_status) first_status = m;
                                                  last_status = m;
                                                });

  const std::vector<std::string> priority = {"--realtime-priority",
                                             std::to_string(options.realtime_priority)};
  std::vector<std::string> ctrl_args = {"--controller", "casc-lugre", "--lcm-url", options.lcm_url};
  std::vector<std::string> sim_args = {"--mode", "realtime", "--lcm-url", options.lcm_url};
  ctrl_args.insert(ctrl_args.end(), priority.begin(), priority.end());
  sim_args.insert(sim_args.end(), priority.begin(), priority.end());
  nhms::ChildProcess ctrl("nhms-ctrl", ctrl_program, ctrl_args);
  nhms::ChildProcess sim("nhms-sim", sim_program, sim_args);
  // Let both settle, then measure.
  const auto settle = Clock::now() + std::chrono::milliseconds(500);
  transport.HandleUntil([&] { return Clock::now() >= settle; }, std::chrono::seconds(2));
  periods_ms.clear();
  latencies_ms.clear();
  measuring = true;
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(options.seconds));
  transport.HandleUntil([&] { return Clock::now() >= end || nhms::StopRequested(); },
                        std::chrono::seconds(static_cast<int>(options.seconds) + 5));
  sim.Stop(std::chrono::seconds(2));
  ctrl.Stop(std::chrono::seconds(2));

  std::vector<double> jitter_ms;
  for (double p : periods_ms) jitter_ms.push_back(std::fabs(p - 5.0));
  double total_ms = 0;
  for (double p : periods_ms) total_ms += p;
  const double mean_period = periods_ms.empty() ? 0.0 : total_ms / periods_ms.size();
  std::printf(
      "realtime mode, 200 Hz, %.0f s, priority %d: %zu periods, rate %.3f Hz (load "
      "average %s)\n",
      options.seconds, options.realtime_priority, periods_ms.size(),
      mean_period > 0 ? 1e3 / mean_period : 0.0, LoadAverage().c_str());
  if (first_status && last_status) {
    const auto steps = last_status->steps - first_status->steps;
    const auto missing = last_status->commands_missing - first_status->commands_missing;
    std::printf("  periods without their command   %lld of %lld (%.3f %%)   watchdog trips %lld\n",
                static_cast<long long>(missing), static_cast<long long>(steps),
                steps > 0 ? 100.0 * static_cast<double>(missing) / static_cast<double>(steps) : 0.0,
                static_cast<long long>(last_status->watchdog_trips - first_status->watchdog_trips));
  }
  std::printf("  period jitter |T_k - 5 ms|   median %7.3f ms   p99 %7.3f ms   max %7.3f ms\n",
              Median(jitter_ms), Quantile(jitter_ms, 0.99),
              jitter_ms.empty() ? 0.0 : *std::max_element(jitter_ms.begin(), jitter_ms.end()));
  std::printf(
      "  command latency (sensor k -> command k, %zu)   median %7.3f ms   p99 %7.3f ms   max %7.3f "
      "ms\n",
      latencies_ms.size(), Median(latencies_ms), Quantile(latencies_ms, 0.99),
      latencies_ms.empty() ? 0.0 : *std::max_element(latencies_ms.begin(), latencies_ms.end()));
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-bench-lcm", [&] {
    Options options;
    CLI::App app{
        "nhms-bench-lcm: lockstep real-time factor over LCM vs in process; realtime "
        "jitter and command latency"};
    app.add_option("--controller", options.controllers, "controllers of the lockstep part")
        ->capture_default_str();
    app.add_option("--repeats", options.repeats, "lockstep runs per controller")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--seconds", options.seconds, "wall time of the realtime part, s")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--lcm-url", options.lcm_url, "LCM URL (udpm on loopback)")
        ->capture_default_str();
    app.add_flag("--realtime-only", options.realtime_only, "skip the lockstep part");
    app.add_option("--realtime-priority", options.realtime_priority,
                   "realtime part: nhms-sim and nhms-ctrl under SCHED_FIFO at this priority "
                   "(0: ordinary processes)")
        ->capture_default_str();
    nhms::ParseCommandLine(app, argc, argv);
    nhms::InstallStopSignals();
    if (!options.realtime_only) LockstepBesideInProcess(options);
    RealtimeJitterAndLatency(options);
    return nhms::kExitOk;
  });
}
