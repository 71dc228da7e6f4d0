#pragma once
// One closed-loop run as two processes over LCM (nhms-run --transport lcm): nhms-ctrl and
// nhms-sim --mode lockstep started as children on the experiment's URL and channels, the run's
// trace assembled from their sensor and controller-state messages (TraceAssembler), both children
// stopped when it is over. Lockstep makes the trace the in-process run's, bit for bit.
//
// An outside controller (nhms-run --controller-command) takes nhms-ctrl's place: any program, told
// the URL and prefix in $LCM_DEFAULT_URL and $NHMS_CHANNEL_PREFIX and given the run's key on the
// descriptor $NHMS_KEY_FD; the sim then owns the scenario
// (nhms-sim --scenario, NHMS_REFERENCE), and the trace comes from the sensors, the references and
// the controller's commands (TraceAssembler).

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nhms/control/scenario.h"
#include "nhms/experiment/trace.h"
#include "nhms/nodes/sim_node.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/lcm_url.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/raw_subscription.h"

namespace nhms {

struct LcmExperimentOptions {
  std::string lcm_url = DefaultLcmUrl();
  std::string channel_prefix = kDefaultChannelPrefix;
  std::string scenario = kPaperScenario;
  double duration_s = 0;                      // simulated, s; > 0
  double period_s = SimOptions{}.period_s;    // control period (the config's): the sim's --period
  bool ideal_inner_loop = false;              // passed to nhms-sim
  std::string model_path;                     // nhms-sim --model; empty: its default
  std::string config_path;                    // nhms-ctrl --config; empty: its default
  std::vector<std::string> config_overrides;  // --set KEY=VALUE for nhms-ctrl and nhms-sim
  std::string program_dir;  // where nhms-sim and nhms-ctrl are; empty: beside this program
  // The outside controller's program and arguments (a name without '/' is looked up on PATH);
  // empty: nhms-ctrl --controller CONTROLLER.
  std::vector<std::string> controller_command;
  // Each run draws a fresh message key, signs and checks with it and hands it to its children on
  // a pipe ($NHMS_KEY_FD, transport/key_options.h); true: none, nothing signed or checked
  // (nhms-sim and nhms-ctrl get --insecure, an outside controller $NHMS_INSECURE=1).
  bool insecure = false;
  std::chrono::milliseconds stop_grace{2000};         // SIGTERM to SIGKILL
  std::function<bool()> stop_requested;               // polled; true stops both children
  std::function<void(double fraction)> on_progress;   // of the run's periods
  std::function<void(const RawMessage&)> on_message;  // every message on the channels (a log)
};

struct LcmRun {
  RunTrace trace;                            // transport "lcm"
  std::optional<sim_status_t> final_status;  // the sim's last (finished) status, if it came
};

// controller: nhms-ctrl's --controller; with a controller_command, the name the trace gets ("": the
// name its commands carry, else the program's file name). RuntimeFault when a child cannot start
// or dies ("nhms-ctrl (casc-lugre) died: signal 9"), on a stop request, or when the trace lacks
// periods; InputError when an nhms program is missing, the URL is refused, or a sim already
// publishes on the run's channels (heard within 100 ms, while the sim starts and listens itself,
// before the controller starts). An outside controller still running when the sim has finished
// is sent SIGTERM, and may end by it.
LcmRun RunLcmExperiment(const std::string& controller, const LcmExperimentOptions& options);

// Before any run over LCM, by the program that owns the plant (nhms-run loads none): nhms-sim
// --check says whether runs of `controllers` (none: an outside controller, at control_period)
// would start on options.model_path with options.config_path and options.scenario
// (CheckRunsAgainstModel). Its refusal comes back as the InputError it is, in its words;
// RuntimeFault if it cannot run or fails otherwise.
void CheckRunsInTheSim(const std::vector<std::string>& controllers,
                       const LcmExperimentOptions& options);

}  // namespace nhms
