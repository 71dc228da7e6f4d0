#pragma once
// Rebuilds RunTraces from the messages of the LCM loop: sensor k (from the sim) paired with
// controller state k (from the controller), in seq order. Live (nhms-run --transport lcm) or from
// an LCM log (nhms-report), so it takes the messages in any interleaving of the two streams:
//   - repeats of a seq (lockstep recovery) are kept once, the first copy;
//   - a stream whose seq goes back to 0 starts a new sim run (an epoch), so a log may hold several;
//     each stream counts its own epochs, so the sensors of run 2 may arrive before the last
//     controller states of run 1;
//   - within an epoch, the run splits where the controller name changes (a controller taking
//     over a realtime sim).
// Only seqs with both messages become samples; the others are counted. A controller that publishes
// no controller state (one in another language, docs/interfaces.md) is traced from its commands and
// the references of the scenario's owner instead: for a seq without a controller state, the command
// and the reference of that seq give the sample (reference, u, p_l_desired, z1 = y - y_r; the
// estimates 0).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "nhms/control/controller.h"
#include "nhms/control/trajectory.h"
#include "nhms/core/signals.h"
#include "nhms/experiment/trace.h"
#include "nhms/transport/messages.h"

namespace nhms {

struct TraceAssemblerStats {
  std::int64_t sensors = 0;            // sensor messages taken, repeats included
  std::int64_t controller_states = 0;  // controller state messages taken, repeats included
  std::int64_t commands = 0;           // command messages taken, repeats included
  std::int64_t references = 0;         // reference messages taken, repeats included
  std::int64_t duplicates = 0;         // messages whose seq the epoch already had
};

class TraceAssembler {
 public:
  // transport: what the traces report ("lcm" live, "log" from a log file).
  explicit TraceAssembler(std::string transport);

  // receive_utime: wall clock at receipt, us (LCM's receive timestamp or the log event's); the
  // span of a run's receive times is its wall_time_s. 0 when unknown.
  void AddSensor(const sensor_t& message, std::int64_t receive_utime = 0);
  void AddControllerState(const controller_state_t& message, std::int64_t receive_utime = 0);
  void AddCommand(const command_t& message, std::int64_t receive_utime = 0);
  void AddReference(const reference_t& message);
  // The sim's status tells whether its run has an ideal inner loop; it applies to the sim's
  // current epoch (the sim publishes it after the sensor message of the same period).
  void AddSimStatus(const sim_status_t& message);

  // Every run so far: epochs in order, within an epoch the controllers in the order of their
  // seqs. Runs without a paired sample are left out. With `complete`, also per run whether it
  // is there to its end: false for the last run of an epoch whose sim published statuses but
  // not its final one (finished = true), and for the runs a controller handed over; true where
  // no status came to tell (messages written by hand).
  std::vector<RunTrace> Traces(std::vector<bool>* complete = nullptr) const;

  // Seqs so far with one of the two messages only (e.g. the sensor a run ended on, unanswered).
  std::int64_t CountUnpaired() const;

  const TraceAssemblerStats& stats() const { return stats_; }

 private:
  struct StampedSensor {
    SensorSample sample;
    std::int64_t receive_utime = 0;
  };
  struct StampedState {
    ControllerState state;
    std::string controller;
    std::int64_t receive_utime = 0;
  };
  struct StampedCommand {
    ControlOutput output;
    std::string controller;
    std::int64_t receive_utime = 0;
  };
  struct Epoch {
    std::map<std::int64_t, StampedSensor> sensors;    // by seq
    std::map<std::int64_t, StampedState> states;      // by seq
    std::map<std::int64_t, StampedCommand> commands;  // by seq
    std::map<std::int64_t, Reference> references;     // by seq
    bool ideal_inner_loop = false;
    double u_max = 0;          // V, of its sim's status
    std::string sim_mode;      // of its sim's status: "lockstep", "realtime"; empty: none came
    bool status_seen = false;  // a status of this epoch's sim came
    bool finished = false;     // its final one came
  };
  // Where one stream is: its epoch and the highest seq it has seen there.
  struct StreamPosition {
    std::size_t epoch = 0;
    std::int64_t highest_seq = -1;
  };

  // The epoch of a message with `seq` on `stream`, advancing it when seq goes back to 0.
  Epoch& EpochFor(StreamPosition& stream, std::int64_t seq);
  // The controller state of `seq` in `epoch`: the one published, else one from the command and
  // the reference; false when there is neither.
  static bool StateOf(const Epoch& epoch, std::int64_t seq, const SensorSample& sensor,
                      StampedState& state);

  std::string transport_;
  std::vector<Epoch> epochs_;
  StreamPosition sensor_stream_;
  StreamPosition state_stream_;
  StreamPosition command_stream_;
  StreamPosition reference_stream_;
  TraceAssemblerStats stats_;
};

}  // namespace nhms
