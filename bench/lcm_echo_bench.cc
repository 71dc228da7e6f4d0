// nhms-bench-echo: the bare LCM round trip, the floor of one lockstep period's transport
// (docs/performance.md). Two processes and nothing else: this one publishes a signed sensor-sized
// message (a sensor_t with its HMAC-SHA-256, docs/interfaces.md, authentication) on one channel,
// the echo peer (this program with --echo, started and stopped by it) checks its MAC and
// publishes it back, signed, on another; the next goes out when the echo of the last is in. No
// plant, no controller: what remains is LCM's udpm on loopback, its receive thread and notify
// pipe on both ends, and one signature and one check each way, as a lockstep period has them
// (sensor sim -> ctrl, command ctrl -> sim).
//   build/bin/nhms-bench-echo [--round-trips N] [--repeats R] [--lcm-url URL] [--json]
// Prints the median of R runs of N round trips (default 2400, one paper run's periods).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/core/stop_signal.h"
#include "nhms/process/child_process.h"
#include "nhms/transport/key_options.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/message_key.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

namespace {

using Clock = std::chrono::steady_clock;

constexpr char kPing[] = "NHMS_BENCH_ECHO_PING";
constexpr char kPong[] = "NHMS_BENCH_ECHO_PONG";

struct Options {
  int round_trips = 2400;  // the paper scenario's periods: 12 s at 200 Hz
  int repeats = 5;
  std::string lcm_url = "udpm://239.255.76.67:7698?ttl=0";  // this benchmark's own port
  bool json = false;
  bool echo = false;  // internal: be the echo peer
};

// A sensor message as the sim sends one (its size and fields), numbered `seq`.
nhms::sensor_t SensorMessage(std::int64_t seq) {
  nhms::SensorSample s;
  s.t = 0.005 * static_cast<double>(seq);
  s.y = 4.9e-3;
  s.v = 1e-4;
  s.p_a = 51e5;
  s.p_b = 49e5;
  nhms::sensor_t m = nhms::ToSensorMessage(s, seq);
  m.sim_session = 0x123456789;
  m.controller_session = 0x987654321;
  return m;
}

// The peer: every authentic ping goes back as a pong, until stopped.
int Echo(const std::string& url) {
  nhms::LcmTransport transport(url);
  transport.Authenticate(nhms::ReadKeyFromDescriptor(nhms::kKeyDescriptor, "$NHMS_KEY_FD"));
  nhms::Subscription<nhms::sensor_t> pings(
      transport, kPing, [&](const nhms::sensor_t& m) { transport.Publish(kPong, m); });
  while (!nhms::StopRequested()) transport.HandleFor(std::chrono::milliseconds(100));
  return nhms::kExitOk;
}

// The read end of a pipe holding `key`, for the peer to inherit as kKeyDescriptor.
int KeyPipe(const nhms::MessageKey& key) {
  int fds[2];
  if (pipe(fds) != 0) throw nhms::RuntimeFault("nhms-bench-echo: pipe failed");
  const std::string text = key.Hex() + "\n";
  const bool written = write(fds[1], text.data(), text.size()) == static_cast<ssize_t>(text.size());
  close(fds[1]);
  if (!written) throw nhms::RuntimeFault("nhms-bench-echo: writing the key's pipe failed");
  return fds[0];
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int Measure(const Options& options) {
  const nhms::MessageKey key = nhms::MessageKey::Fresh();
  nhms::LcmTransport transport(options.lcm_url);  // refuses a route not through loopback first
  transport.Authenticate(key);
  std::int64_t echoed = -1;  // seq of the last authentic pong
  nhms::Subscription<nhms::sensor_t> pongs(transport, kPong,
                                           [&](const nhms::sensor_t& m) { echoed = m.seq; });

  const int key_fd = KeyPipe(key);
  nhms::ChildProcess peer(
      "nhms-bench-echo --echo", nhms::ProgramBesideThisOne("nhms-bench-echo"),
      {"--echo", "--lcm-url", options.lcm_url},
      {std::string(nhms::kKeyDescriptorVariable) + "=" + std::to_string(nhms::kKeyDescriptor)},
      nhms::ChildOutput::kOurStderr, key_fd, nhms::kKeyDescriptor);
  close(key_fd);

  // Until the peer answers: a ping every 10 ms, for up to 5 s.
  std::int64_t seq = 0;
  const auto give_up = Clock::now() + std::chrono::seconds(5);
  while (echoed < 0) {
    if (Clock::now() > give_up || peer.Exited()) {
      throw nhms::RuntimeFault("nhms-bench-echo: the echo peer did not answer within 5 s");
    }
    transport.Publish(kPing, SensorMessage(seq++));
    transport.HandleFor(std::chrono::milliseconds(10));
  }
  transport.HandleFor(std::chrono::milliseconds(50));  // late answers to the warm-up pings

  std::vector<double> totals_s, round_trip_max_s;
  for (int r = 0; r < options.repeats && !nhms::StopRequested(); ++r) {
    double slowest = 0;
    const auto start = Clock::now();
    for (int k = 0; k < options.round_trips; ++k) {
      const std::int64_t this_seq = seq++;
      const auto sent = Clock::now();
      transport.Publish(kPing, SensorMessage(this_seq));
      if (!transport.HandleUntil([&] { return echoed == this_seq; }, std::chrono::seconds(1))) {
        throw nhms::RuntimeFault("nhms-bench-echo: no echo of message " + std::to_string(this_seq) +
                                 " within 1 s");
      }
      slowest = std::max(slowest, std::chrono::duration<double>(Clock::now() - sent).count());
    }
    totals_s.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    round_trip_max_s.push_back(slowest);
  }
  peer.Stop(std::chrono::seconds(2));
  if (totals_s.empty()) return nhms::kExitOk;

  const double total = Median(totals_s);
  const double per_trip_us = total / options.round_trips * 1e6;
  if (options.json) {
    std::printf(
        "{\"round_trips\": %d, \"repeats\": %zu, \"total_s\": %.6g, \"round_trip_us\": "
        "%.4g, \"slowest_us\": %.4g, \"signed\": true, \"lcm_url\": \"%s\"}\n",
        options.round_trips, totals_s.size(), total, per_trip_us, Median(round_trip_max_s) * 1e6,
        options.lcm_url.c_str());
  } else {
    std::printf(
        "%d round trips of a signed sensor_t over %s, median of %zu runs: %.4g s, "
        "%.4g us each (slowest of a run, median: %.4g us)\n",
        options.round_trips, options.lcm_url.c_str(), totals_s.size(), total, per_trip_us,
        Median(round_trip_max_s) * 1e6);
  }
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-bench-echo", [&] {
    Options options;
    CLI::App app{
        "nhms-bench-echo: the round trip of a signed sensor message between two "
        "processes over LCM, nothing else"};
    app.add_option("--round-trips", options.round_trips, "round trips per run")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--repeats", options.repeats, "runs; the median is printed")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--lcm-url", options.lcm_url, "LCM URL (udpm on loopback, ttl=0)")
        ->capture_default_str();
    app.add_flag("--json", options.json, "print one JSON object on stdout");
    app.add_flag("--echo", options.echo, "be the echo peer (started by this program)");
    nhms::ParseCommandLine(app, argc, argv);
    nhms::InstallStopSignals();
    return options.echo ? Echo(options.lcm_url) : Measure(options);
  });
}
