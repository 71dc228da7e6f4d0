#pragma once
// The controller end of the loop (nhms-ctrl; in process, closed_loop.h): each new sensor message
// gets one ControlNode::Step, answered with the command (echoing its seq and utime), the controller
// state and the reference it tracked (NHMS_REFERENCE: nhms-ctrl owns its scenario). A repeated seq
// (the sim's lockstep recovery) gets the same answer again from a cache, no second Step, so a lost
// packet leaves no trace in the numbers. All the work happens in the subscriptions' handlers:
// whoever handles the transport drives the responder.
//
// Isolation (docs/interfaces.md): the responder draws a session id and serves one sim session. A
// sensor message that names another controller as the sim's partner is never answered: a newcomer
// is refused (InputError), a partner the sim has let go after a silence is told so (RuntimeFault).
// Sensor messages of another sim are counted, not answered, while the served one is alive. On an
// authenticated transport, sensor, status and setpoint messages whose MAC does not check are
// counted and named in the controller state and never acted on (transport.h).
// Following setpoints, it answers each at once on NHMS_SETPOINT_ANSWER (setpoint_answer.h).

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "nhms/nodes/control_node.h"
#include "nhms/nodes/unauthenticated_senders.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"
#include "nhms/transport/transport.h"

namespace nhms {

struct ControlResponderOptions {
  double duration_s = 0;          // answer sensor messages with t < duration only; 0: all
  bool follow_setpoints = false;  // the node's scenario is a SetpointScenario: follow NHMS_SETPOINT
  // The served sim's silence (wall time) after which another sim's sensor messages are answered,
  // as a new run.
  std::chrono::milliseconds takeover_after{500};
  // The config the node was built from: the served sim's status must agree with it on u_max,
  // and on the stroke when following setpoints. nullptr: only the period is checked.
  const ControllerConfig* config = nullptr;
  // The sim bypasses the valve (--ideal-inner-loop): the node's controller is told
  // (Controller::BypassInnerLoop), and the served sim's status must say the same.
  bool ideal_inner_loop = false;
};

struct ControlResponderStats {
  std::int64_t answered = 0;          // sensor messages stepped and answered
  std::int64_t repeats_answered = 0;  // repeated seqs answered from the cache
  std::int64_t sensors_old = 0;       // seq below the one answered last (0 too): ignored
  std::int64_t sensors_refused = 0;   // not finite: ignored
  std::int64_t runs = 0;              // sim runs served (a new sim session starts one)
  std::int64_t setpoints_taken = 0;
  std::int64_t setpoints_beyond_stroke = 0;  // refused: beyond the stroke less its margin
  std::int64_t setpoints_non_finite = 0;     // refused: not finite
  std::int64_t sensors_other_sim = 0;        // of a sim other than the one served: not answered
};

class ControlResponder {
 public:
  // controller: the name the messages carry. InputError if follow_setpoints is asked of a node
  // whose scenario is not a SetpointScenario. Handling the transport throws InputError when the
  // served sim's first status declares another control period than the node's (nhms-sim
  // --period against the config's), another u_max or a shorter stroke than options.config's, or
  // when the sim there obeys another controller; RuntimeFault when the
  // sim it served has taken another controller after this one fell silent, and, with nothing
  // published for that message, when the controller's command or state goes non-finite
  // (ControlNode::Step).
  ControlResponder(Transport& transport, const ChannelNames& channels, ControlNode& node,
                   std::string controller, const ControlResponderOptions& options = {});

  // The sim this responder serves has said it is done (its final status), or it has gone past
  // the duration: nhms-ctrl may leave. Only after at least one answer.
  bool finished() const { return finished_; }

  const ControlResponderStats& stats() const { return stats_; }
  std::int64_t session() const { return session_; }
  std::int64_t served_sim() const { return served_sim_; }  // 0: none yet
  std::int64_t setpoints_undecodable() const { return setpoints_.undecodable_count(); }
  std::int64_t sensors_undecodable() const { return sensors_.undecodable_count(); }
  // Messages whose MAC did not check, all channels; the newest one's claim.
  std::int64_t unauthenticated() const;
  const std::string& newest_unauthenticated() const { return unauthenticated_.newest(); }

 private:
  void OnSensor(const sensor_t& sensor);
  void OnSimStatus(const sim_status_t& status);
  // InputError unless the sim's declared period, u_max and stroke are the controller's.
  void CheckSim(const sim_status_t& status) const;
  // Throws unless the sensor's sim obeys no controller or this one.
  void CheckPartner(const sensor_t& sensor);
  void OnSetpoint(const setpoint_t& setpoint);
  void Publish();  // the cached answer

  Transport& transport_;
  ChannelNames channels_;
  ControlNode& node_;
  std::string controller_;
  ControlResponderOptions options_;
  ControlResponderStats stats_;
  std::int64_t session_;
  std::int64_t served_sim_ = 0;
  std::chrono::steady_clock::time_point served_sim_heard_;  // its newest sensor message
  bool paired_ = false;  // the served sim has named this controller as its partner
  bool finished_ = false;
  std::optional<std::int64_t> answered_seq_;
  bool sim_checked_ = false;  // the served sim's status agreed with the controller
  command_t command_{};       // the cached answer to answered_seq_
  controller_state_t state_{};
  reference_t reference_{};  // what the update tracked: nhms-ctrl owns the scenario
  UnauthenticatedSenders unauthenticated_;
  Subscription<sensor_t> sensors_;
  Subscription<setpoint_t> setpoints_;
  Subscription<sim_status_t> sim_status_;
};

}  // namespace nhms
