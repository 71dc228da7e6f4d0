// nhms-ctrl: the controller process (docs/interfaces.md). Answers each sensor message with one
// update of the controller and publishes the command and the controller state
// (nodes/control_responder.h); a repeated sensor message gets the same answer again. With
// --scenario setpoint it follows NHMS_SETPOINT (e.g. from nhms-setpoint); --scenario FILE.csv reads
// the reference from a file. A controller whose command or state goes non-finite stops answering
// and exits 3, the time and its last finite state on stderr; the sim's watchdog takes over.
//
// It says on stdout what it is and does (one start line; waiting for a sim, paired, lost;
// nodes/peer_announcer.h) unless --quiet.
//
// It exits 0 when the sim it serves publishes its final status (finished), on SIGINT/SIGTERM, or
// with --duration S once the sim has gone past S s of simulated time.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "nhms/control/config_overrides.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/control/scenario.h"
#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/program.h"
#include "nhms/core/stop_signal.h"
#include "nhms/nodes/control_node.h"
#include "nhms/nodes/control_responder.h"
#include "nhms/nodes/peer_announcer.h"
#include "nhms/nodes/realtime_priority.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/key_options.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/lcm_url.h"
#include "nhms/transport/session_id.h"

namespace {

// How long one wait in LCM may last: the latency of noticing a stop request.
constexpr auto kWait = std::chrono::milliseconds(50);
// A served sim whose sensor messages stop for this long (wall time) is reported lost.
constexpr auto kSimLostAfter = std::chrono::seconds(1);

struct CtrlOptions {
  std::string controller = "casc-lugre";
  std::string config_path;
  std::string scenario = nhms::kPaperScenario;
  std::string lcm_url = nhms::DefaultLcmUrl();
  std::string channel_prefix = nhms::kDefaultChannelPrefix;
  double duration_s = 0;
  int realtime_priority = 0;  // SCHED_FIFO priority; 0: an ordinary process
  bool ideal_inner_loop = false;
  nhms::KeyFlags key;  // --key FILE, --insecure
  bool quiet = false;
  std::vector<std::string> overrides;  // --set KEY=VALUE
};

// The start line: who it is, where it listens, what it runs.
std::string StartLine(const CtrlOptions& options, const nhms::ControllerConfig& config,
                      const nhms::ControlResponder& responder) {
  const double period = config.PeriodOf(options.controller);
  return "nhms-ctrl: " + options.controller + " on " + options.lcm_url + ", channels " +
         options.channel_prefix + "*, scenario " + options.scenario + ", period " +
         nhms::FormatNumber(period) + " s (" + nhms::FormatNumber(1 / period) + " Hz)" +
         (options.ideal_inner_loop ? ", ideal inner loop" : "") + ", config " + config.source +
         ", " + nhms::DescribeSession(responder.session());
}

int Run(const CtrlOptions& options) {
  nhms::InstallStopSignals();
  nhms::StopWithParent();
  const nhms::ControllerConfig config = nhms::LoadControllerConfig(
      options.config_path.empty() ? nhms::DefaultControllerConfigPath() : options.config_path,
      options.overrides);
  const auto node = nhms::MakeControlNode(options.controller, options.scenario, config);
  // Priority before LCM starts: its receive thread inherits it (realtime_priority.h).
  const nhms::MessageKeyChoice key = nhms::ChooseMessageKey(options.key, "nhms-ctrl");
  if (options.realtime_priority > 0) nhms::EnterRealtimePriority(options.realtime_priority);
  nhms::LcmTransport transport(options.lcm_url);
  nhms::ApplyMessageKey(key, transport);
  nhms::ControlResponderOptions responder_options;
  responder_options.duration_s = options.duration_s;
  responder_options.follow_setpoints = options.scenario == nhms::kSetpointScenario;
  responder_options.config = &config;  // the sim's u_max and stroke must be the config's
  responder_options.ideal_inner_loop = options.ideal_inner_loop;
  const nhms::ChannelNames channels(options.channel_prefix);
  nhms::ControlResponder responder(transport, channels, *node, options.controller,
                                   responder_options);
  std::FILE* talk = options.quiet ? nullptr : stdout;
  if (talk != nullptr) {
    // How its messages are signed, or loudly that they are not (key_options.h).
    std::fprintf(talk, "%s, %s\n", StartLine(options, config, responder).c_str(),
                 key.description.c_str());
    std::fflush(talk);
  }
  nhms::PeerAnnouncer peer(talk, "nhms-ctrl", "sim",
                           "on " + channels.sensor + " (" + options.lcm_url + ")");
  std::int64_t heard = -1;  // sensor messages answered, repeats included, at the last look
  auto heard_at = std::chrono::steady_clock::now();
  while (!nhms::StopRequested() && !responder.finished()) {
    transport.HandleFor(kWait);
    const auto now = std::chrono::steady_clock::now();
    const std::int64_t answered = responder.stats().answered + responder.stats().repeats_answered;
    if (answered != heard) {
      if (heard >= 0) heard_at = now;
      heard = answered;
    }
    const bool live = responder.served_sim() != 0 && now - heard_at < kSimLostAfter;
    peer.Update(live ? responder.served_sim() : 0, now);
  }
  if (talk != nullptr && responder.finished()) {
    std::fprintf(talk, "nhms-ctrl: done with the sim (%s): its run finished or passed --duration\n",
                 nhms::DescribeSession(responder.served_sim()).c_str());
    std::fflush(talk);
  }

  const nhms::ControlResponderStats& stats = responder.stats();
  if (stats.setpoints_beyond_stroke + stats.setpoints_non_finite +
          responder.setpoints_undecodable() >
      0) {
    std::fprintf(stderr,
                 "nhms-ctrl: refused %lld setpoint(s) beyond the stroke less its margin "
                 "(|position| <= %s m), %lld not finite and %lld that did not decode\n",
                 static_cast<long long>(stats.setpoints_beyond_stroke),
                 nhms::FormatNumber(config.setpoint.limit()).c_str(),
                 static_cast<long long>(stats.setpoints_non_finite),
                 static_cast<long long>(responder.setpoints_undecodable()));
  }
  if (stats.sensors_refused + responder.sensors_undecodable() > 0) {
    std::fprintf(stderr,
                 "nhms-ctrl: ignored %lld sensor message(s) that were not finite and %lld that "
                 "did not decode\n",
                 static_cast<long long>(stats.sensors_refused),
                 static_cast<long long>(responder.sensors_undecodable()));
  }
  if (responder.unauthenticated() > 0) {
    std::fprintf(stderr,
                 "nhms-ctrl: refused %lld message(s) whose MAC did not check (newest: %s)\n",
                 static_cast<long long>(responder.unauthenticated()),
                 responder.newest_unauthenticated().c_str());
  }
  if (stats.sensors_other_sim > 0) {
    std::fprintf(stderr,
                 "nhms-ctrl: ignored %lld sensor message(s) of another sim on %s (served: %s)\n",
                 static_cast<long long>(stats.sensors_other_sim), channels.sensor.c_str(),
                 nhms::DescribeSession(responder.served_sim()).c_str());
  }
  return nhms::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("nhms-ctrl", [&] {
    CtrlOptions options;
    CLI::App app{"nhms-ctrl: a position controller answering nhms-sim over LCM"};
    app.add_option("--controller", options.controller, nhms::JoinedControllerNames(" | "))
        ->check(CLI::IsMember(nhms::ControllerNames()))
        ->capture_default_str();
    app.add_option("--config", options.config_path,
                   "controller YAML (default config/controllers.yaml)");
    app.add_option("--scenario", options.scenario,
                   "paper | setpoint | FILE.csv (setpoint: follow NHMS_SETPOINT messages; "
                   "FILE.csv: header t,r in s and m, or t,r,interp with hold or linear rows)")
        ->capture_default_str();
    app.add_option("--lcm-url", options.lcm_url, "LCM provider URL")->capture_default_str();
    app.add_option("--channel-prefix", options.channel_prefix, "LCM channel prefix")
        ->capture_default_str();
    app.add_option("--duration", options.duration_s,
                   "answer sensor messages up to this simulated time, s, then exit (0 = until "
                   "the sim finishes or a signal)")
        ->capture_default_str();
    app.add_option("--realtime-priority", options.realtime_priority,
                   "run under SCHED_FIFO at this priority (1-99), memory locked; 0: an ordinary "
                   "process")
        ->capture_default_str();
    app.add_flag("--ideal-inner-loop", options.ideal_inner_loop,
                 "the sim runs with --ideal-inner-loop (valve bypassed): the controller's "
                 "pressure-loop estimates hold; the sim's status must agree");
    nhms::AddKeyFlags(app, options.key);
    app.add_option("--set", options.overrides,
                   "KEY=VALUE: change one key of the config for this run, e.g. --set pi.kp=500 "
                   "(repeatable; checked like the file)");
    app.add_flag("--quiet", options.quiet,
                 "print nothing on stdout (no start line, no waiting, paired or lost lines)");
    nhms::ParseCommandLine(app, argc, argv);
    nhms::RequireFlagRange("--duration", options.duration_s, 0, nhms::kMaxFlagDurationS,
                           "s (0: until stopped)");
    nhms::RequireFlagValue("--realtime-priority", options.realtime_priority,
                           options.realtime_priority >= 0, ">= 0 (0: off)");
    return Run(options);
  });
}
