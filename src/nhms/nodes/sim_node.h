#pragma once
// The plant end of the loop (over LCM, or in process: closed_loop.h), what the lockstep and
// realtime protocols share: the plant, the sensor, plant-state and status messages it publishes,
// and the commands it takes through a CommandGate. The protocols (lockstep_sim.h, realtime_sim.h)
// decide when to wait, repeat and step.
//
// Isolation (docs/interfaces.md): the node draws a session id, carries it and the controller it is
// paired with in every sensor message, obeys only that controller, and counts and names (status,
// stderr) any other controller or sim it hears on its channels. On an authenticated transport a
// message whose MAC does not check is counted and named as unauthenticated and never acted on: it
// cannot pair, take over or be judged (authentication, transport.h).

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "nhms/core/control_period.h"
#include "nhms/core/line_budget.h"
#include "nhms/nodes/command_gate.h"
#include "nhms/nodes/live_sim.h"
#include "nhms/nodes/reference_publisher.h"
#include "nhms/nodes/unauthenticated_senders.h"
#include "nhms/plant/plant.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"
#include "nhms/transport/transport.h"

namespace nhms {

struct SimOptions {
  double period_s = kDefaultControlPeriodS;  // control period T, s (1 / --rate): sensor to sensor
  double duration_s = 0;                     // simulated time, s; 0: until stopped
  bool ideal_inner_loop = false;             // the plant takes command.p_l_desired, valve bypassed
  int status_every = 10;                     // periods between sim_status messages
  // The paired controller's silence (wall time) after which another may take over; nhms-sim:
  // --watchdog-ms, the realtime watchdog's time (RealtimeOptions takes its default from here).
  std::chrono::milliseconds takeover_after{50};
  std::function<bool()> stop_requested;  // polled between waits; empty: never
};

// What a protocol counts itself (realtime_sim.h), published in the sim's status; lockstep counts
// nothing of its own.
struct ProtocolCounts {
  std::int64_t commands_missing = 0;  // periods simulated without their answer
  bool watchdog_active = false;       // valve held at 0 V: commands stopped (or not started)
  std::int64_t watchdog_trips = 0;    // times the watchdog took over
};

// What the node counts of a run, published in its status (sim_status_t says what each is).
struct SimCounts {
  std::int64_t steps = 0;
  std::int64_t sensors_sent = 0;
  std::int64_t sensor_repeats = 0;
  std::int64_t commands_applied = 0;
  double u_applied = 0;    // V
  double p_l_applied = 0;  // Pa
};

class SimNode {
 public:
  // mode: "lockstep" or "realtime", for the status. InputError if the period is not a whole
  // number of the plant's MuJoCo timesteps or the status interval is not positive.
  SimNode(Plant& plant, Transport& transport, const ChannelNames& channels, std::string mode,
          const SimOptions& options);

  // What the protocol does with each decoded command, after the gate has judged and counted it.
  using CommandHandler = std::function<void(const command_t&, CommandVerdict)>;
  void OnCommand(CommandHandler handler) { on_command_ = std::move(handler); }

  // Listens on the sensor channel for `listen` of wall time (live_sim.h); InputError naming the
  // channel and the other sim if another sim publishes there (a newcomer is refused, the live
  // pair goes on).
  void RefuseIfAnotherSimIsLive(std::chrono::milliseconds listen = kListenForAnotherSim);

  // The sim owns the scenario: each sensor message goes out after its reference (nullptr: none,
  // the controller owns it). The publisher must outlive the runs.
  void PublishReferences(ReferencePublisher* publisher);

  // A new run: plant, gate, counts and reference reset, seq 0, no partner. Publishes nothing yet.
  // `protocol`: the protocol's own counts, read whenever the status goes out; it must outlive the
  // run (nullptr: none).
  void Start(const ProtocolCounts* protocol = nullptr);
  // Samples the plant as sensor message seq() and publishes it with the plant state, then the
  // status when due (every status_every periods, from seq 0).
  void PublishSensor();
  // Sensor message seq() again, the same sample (lockstep recovery); the partner as it is now;
  // then the status, which an outside controller needs before its first answer (u_max, period).
  void RepeatSensor();
  // Advances the plant over period seq() holding `command` (its u; p_l_desired on an ideal inner
  // loop); nullptr holds 0 V (0 Pa). Then seq() is the next period's, not yet published.
  void Advance(const command_t* command);
  void PublishStatus(bool finished = false);
  // Runs a protocol's loop (lockstep_sim.h, realtime_sim.h); the final status goes out however
  // it ends, a fault included, so monitors and nhms-run see the end. Returns the steps simulated.
  std::int64_t RunToFinalStatus(const std::function<void()>& protocol);

  std::int64_t seq() const { return seq_; }  // of the period now running
  std::int64_t session() const { return session_; }
  double time() const { return plant_.time(); }                     // simulated, s
  bool done() const { return last_seq_ >= 0 && seq_ > last_seq_; }  // the duration is simulated
  bool stop_requested() const { return options_.stop_requested && options_.stop_requested(); }

  const SimOptions& options() const { return options_; }
  const CommandGate& gate() const { return gate_; }
  Transport& transport() { return transport_; }
  const SimCounts& counts() const { return counts_; }

 private:
  Plant& plant_;
  Transport& transport_;
  ChannelNames channels_;
  SimOptions options_;
  // The sensor message about to go out: the partner released if silent, and named.
  void StampSessions();
  void OnOwnChannelSensor(const sensor_t& sensor);  // counts and names another sim's
  void NameUnpaired(const command_t& command);

  std::int64_t session_;
  std::int64_t last_seq_;  // seq of the last period within the duration, -1: no end
  CommandGate gate_;
  Subscription<command_t> commands_;
  Subscription<sensor_t> sensor_channel_;  // to hear another sim on it
  bool started_ = false;                   // after RefuseIfAnotherSimIsLive: name on stderr
  std::int64_t other_sim_sensors_ = 0;
  sensor_t other_sim_heard_{};  // the newest of another sim, authentic or not
  UnauthenticatedSenders unauthenticated_;
  std::int64_t other_sim_named_ = 0;  // the session last named on stderr
  // A line per new session named, at most 10 a minute each: a forger's new session each
  // message is counted in the status, not a flood on stderr.
  LineBudget other_sim_lines_{10, std::chrono::minutes(1)};
  LineBudget unpaired_lines_{10, std::chrono::minutes(1)};
  std::int64_t unpaired_named_ = 0;  // the controller session last named on stderr
  CommandHandler on_command_;
  ReferencePublisher* references_ = nullptr;
  std::int64_t seq_ = 0;
  sensor_t sensor_{};  // the newest published, for repeats
  std::string mode_;
  SimCounts counts_;
  const ProtocolCounts* protocol_ = nullptr;
  std::string unpaired_controller_;  // the newest refused as unpaired: name, pid and session
  std::int64_t last_applied_seq_ = -1;
  std::chrono::steady_clock::time_point start_;
};

// Installs a protocol's command handler for the length of a scope, so that none outlives the
// protocol's locals it refers to.
class CommandHandlerScope {
 public:
  CommandHandlerScope(SimNode& node, SimNode::CommandHandler handler) : node_(node) {
    node_.OnCommand(std::move(handler));
  }
  ~CommandHandlerScope() { node_.OnCommand({}); }
  CommandHandlerScope(const CommandHandlerScope&) = delete;
  CommandHandlerScope& operator=(const CommandHandlerScope&) = delete;

 private:
  SimNode& node_;
};

}  // namespace nhms
