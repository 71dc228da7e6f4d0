// nhms-ctrl: the controller process (docs/interfaces.md). Answers each sensor message with one update of
// the controller and publishes the command and the controller state (nodes/control_responder.h);
// a repeated sensor message gets the same answer again. With --scenario setpoint it follows
// NHMS_SETPOINT (e.g. from nhms-setpoint); --scenario FILE.csv reads the reference from a file.
// A controller whose command or state goes non-finite stops answering and exits 3, the time and
// its last finite state on stderr; the sim's watchdog takes over.
//
// It exits 0 when the sim it serves publishes its final status (finished), on SIGINT/SIGTERM, or
// with --duration S once the sim has gone past S s of simulated time.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <string>

#include "nhms/control/scenario.h"
#include "nhms/nodes/control_node.h"
#include "nhms/control/controller_config.h"
#include "nhms/control/controller_registry.h"
#include "nhms/core/errors.h"
#include "nhms/core/program.h"
#include "nhms/nodes/control_responder.h"
#include "nhms/nodes/realtime_priority.h"
#include "nhms/core/stop_signal.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/lcm_url.h"
#include "nhms/transport/session_id.h"

namespace {

// How long one wait in LCM may last: the latency of noticing a stop request.
constexpr auto kWait = std::chrono::milliseconds(50);

struct CtrlOptions {
  std::string controller = "casc-lugre";
  std::string config_path;
  std::string scenario = nhms::kPaperScenario;
  std::string lcm_url = nhms::DefaultLcmUrl();
  std::string channel_prefix = nhms::kDefaultChannelPrefix;
  double duration_s = 0;
  int realtime_priority = 0;  // SCHED_FIFO priority; 0: an ordinary process
  bool ideal_inner_loop = false;
};

int Run(const CtrlOptions& options) {
  nhms::InstallStopSignals();
  nhms::StopWithParent();
  const nhms::ControllerConfig config = nhms::LoadControllerConfig(
      options.config_path.empty() ? nhms::DefaultControllerConfigPath() : options.config_path);
  const auto node = nhms::MakeControlNode(options.controller, options.scenario, config);
  // Priority before LCM starts: its receive thread inherits it (realtime_priority.h).
  if (options.realtime_priority > 0) nhms::EnterRealtimePriority(options.realtime_priority);
  nhms::LcmTransport transport(options.lcm_url);
  nhms::ControlResponderOptions responder_options;
  responder_options.duration_s = options.duration_s;
  responder_options.follow_setpoints = options.scenario == nhms::kSetpointScenario;
  responder_options.config = &config;  // the sim's u_max and stroke must be the config's
  responder_options.ideal_inner_loop = options.ideal_inner_loop;
  const nhms::ChannelNames channels(options.channel_prefix);
  nhms::ControlResponder responder(transport, channels, *node, options.controller,
                                   responder_options);
  while (!nhms::StopRequested() && !responder.finished()) transport.HandleFor(kWait);

  const nhms::ControlResponderStats& stats = responder.stats();
  const long long refused_setpoints = stats.setpoints_refused + responder.setpoints_undecodable();
  const long long refused_sensors = stats.sensors_refused + responder.sensors_undecodable();
  if (refused_setpoints > 0 || refused_sensors > 0) {
    std::fprintf(stderr,
                 "nhms-ctrl: refused %lld setpoint(s) and %lld sensor message(s) that were not "
                 "finite or did not decode\n",
                 refused_setpoints, refused_sensors);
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
                   "FILE.csv: header t,r in s and m)")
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
    nhms::ParseCommandLine(app, argc, argv);
    nhms::RequireFlagValue("--duration", options.duration_s, options.duration_s >= 0, ">= 0 s");
    nhms::RequireFlagValue("--realtime-priority", options.realtime_priority,
                           options.realtime_priority >= 0, ">= 0 (0: off)");
    return Run(options);
  });
}
