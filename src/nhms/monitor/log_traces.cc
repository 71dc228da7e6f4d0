#include "nhms/monitor/log_traces.h"

#include <cmath>

#include "nhms/core/errors.h"
#include "nhms/transport/event_log_reader.h"
#include "nhms/monitor/message_fields.h"
#include "nhms/transport/decode_exactly.h"
#include "nhms/transport/messages.h"

namespace nhms {
namespace {

// Samples come at whole multiples of the control period (the smallest step between two).
std::int64_t MissingPeriods(const RunTrace& trace) {
  double period = 0;
  for (std::size_t i = 1; i < trace.samples.size(); ++i) {
    const double dt = trace.samples[i].sensor.t - trace.samples[i - 1].sensor.t;
    if (dt > 0 && (period == 0 || dt < period)) period = dt;
  }
  std::int64_t missing = 0;
  for (std::size_t i = 1; period > 0 && i < trace.samples.size(); ++i) {
    const double dt = trace.samples[i].sensor.t - trace.samples[i - 1].sensor.t;
    missing += std::llround(dt / period) - 1;
  }
  return missing;
}

template <class Msg>
Msg DecodeLogged(const std::string& path, const LoggedEvent& event, const char* type) {
  Msg message{};
  if (!DecodeExactly(message, event.data, event.size)) {
    throw InputError(path + ": event " + std::to_string(event.eventnum) + " at byte " +
                     std::to_string(event.offset) + " on " + event.channel +
                     " does not decode as " + type + " (" + std::to_string(event.size) + " bytes)");
  }
  return message;
}

}  // namespace

LogTraces ReadLogTraces(const std::string& path, const ChannelNames& channels) {
  TraceAssembler assembler("log");
  LogTraces out;
  const EventLogExtent extent = ReadEventLog(path, [&](const LoggedEvent& event) {
    if (event.channel == channels.sensor) {
      assembler.AddSensor(DecodeLogged<sensor_t>(path, event, "nhms.sensor_t"), event.timestamp);
    } else if (event.channel == channels.controller_state) {
      assembler.AddControllerState(
          DecodeLogged<controller_state_t>(path, event, "nhms.controller_state_t"),
          event.timestamp);
    } else if (event.channel == channels.sim_status) {
      assembler.AddSimStatus(DecodeLogged<sim_status_t>(path, event, "nhms.sim_status_t"));
    }
  });
  out.events = extent.events;
  out.intact_bytes = extent.intact_bytes;
  out.lost_bytes = extent.lost_bytes;
  out.traces = assembler.Traces(&out.complete);
  for (const RunTrace& trace : out.traces) out.missing_periods.push_back(MissingPeriods(trace));
  out.unpaired = assembler.CountUnpaired();
  out.assembled = assembler.stats();
  if (out.traces.empty()) {
    throw InputError(path + ": no nhms closed-loop run in this LCM log (" +
                     std::to_string(out.assembled.sensors) + " messages on " + channels.sensor +
                     ", " + std::to_string(out.assembled.controller_states) + " on " +
                     channels.controller_state + ", " + std::to_string(out.events) +
                     " events in all)");
  }
  return out;
}

}  // namespace nhms
