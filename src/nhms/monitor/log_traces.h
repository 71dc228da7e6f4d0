#pragma once
// The closed-loop runs in an LCM event log (nhms-run --log or a stock lcm-logger recording): the
// sensor and controller-state messages of one experiment's channels, paired by TraceAssembler.

#include <cstdint>
#include <string>
#include <vector>

#include "nhms/experiment/trace.h"
#include "nhms/experiment/trace_assembler.h"
#include "nhms/transport/channel_names.h"

namespace nhms {

struct LogTraces {
  std::vector<RunTrace> traces;  // transport "log"; wall_time_s: the span of the event times
  // Per trace: control periods missing between its first and last sample, where the recorder
  // lost both messages or one of them (e.g. lcm-logger falling behind a lockstep run).
  std::vector<std::int64_t> missing_periods;
  // Per trace: its sim's final status is in the log, so the run is there to its end.
  std::vector<bool> complete;
  std::int64_t events = 0;        // intact events in the log, every channel
  std::int64_t intact_bytes = 0;  // where the last intact event ends
  std::int64_t lost_bytes = 0;    // a cut-off event after it (0: the log is whole)
  std::int64_t unpaired = 0;      // seqs with only one of the two messages
  // Events on the experiment's channels that do not decode as their type: skipped and counted,
  // as the live programs skip them; the first one's place and type, for the warning.
  std::int64_t undecodable = 0;
  std::string first_undecodable;
  TraceAssemblerStats assembled;
};

// InputError naming the file when it is not an LCM log (event_log_reader.h; one cut short is read
// to its last intact event and says so in lost_bytes), when a sim status has a valve range u_max
// that is not finite and > 0 (naming the event and its byte offset), or when the log holds no
// sensor and controller-state pair. A message on the experiment's channels that does not decode
// as its type is skipped and counted (undecodable), as the live programs do.
LogTraces ReadLogTraces(const std::string& path, const ChannelNames& channels);

}  // namespace nhms
