#include "nhms/monitor/log_traces.h"

#include <cmath>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/monitor/message_fields.h"
#include "nhms/transport/decode_exactly.h"
#include "nhms/transport/event_log_reader.h"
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

std::string Place(const std::string& path, const LoggedEvent& event) {
  return path + ": event " + std::to_string(event.eventnum) + " at byte " +
         std::to_string(event.offset) + " on " + event.channel;
}

// The event as a Msg, or false after counting it in `out` (the first one described): a packet
// the live programs skipped and counted (a stray sender, a forgery) does not void the log.
template <class Msg>
bool DecodeLogged(const std::string& path, const LoggedEvent& event, const char* type, Msg* message,
                  LogTraces* out) {
  *message = Msg{};
  if (DecodeExactly(*message, event.data, event.size)) return true;
  if (out->undecodable++ == 0) {
    out->first_undecodable = Place(path, event) + " does not decode as " + type + " (" +
                             std::to_string(event.size) + " bytes)";
  }
  return false;
}

}  // namespace

LogTraces ReadLogTraces(const std::string& path, const ChannelNames& channels) {
  TraceAssembler assembler("log");
  LogTraces out;
  const EventLogExtent extent = ReadEventLog(path, [&](const LoggedEvent& event) {
    if (event.channel == channels.sensor) {
      sensor_t sensor;
      if (DecodeLogged(path, event, "nhms.sensor_t", &sensor, &out)) {
        assembler.AddSensor(sensor, event.timestamp);
      }
    } else if (event.channel == channels.controller_state) {
      controller_state_t state;
      if (DecodeLogged(path, event, "nhms.controller_state_t", &state, &out)) {
        assembler.AddControllerState(state, event.timestamp);
      }
    } else if (event.channel == channels.command) {
      command_t command;  // refused by the sim too (counted in its status)
      if (DecodeLogged(path, event, "nhms.command_t", &command, &out)) {
        assembler.AddCommand(command, event.timestamp);
      }
    } else if (event.channel == channels.reference) {
      reference_t reference;
      if (DecodeLogged(path, event, "nhms.reference_t", &reference, &out)) {
        assembler.AddReference(reference);
      }
    } else if (event.channel == channels.sim_status) {
      sim_status_t status;
      if (!DecodeLogged(path, event, "nhms.sim_status_t", &status, &out)) return;
      // The valve range the run's saturation is judged by: a sim never sends another.
      if (!(std::isfinite(status.u_max) && status.u_max > 0)) {
        throw InputError(Place(path, event) + ": the sim status has u_max " +
                         FormatNumber(status.u_max, 6) +
                         " V; a valve range must be finite and "
                         "> 0");
      }
      assembler.AddSimStatus(status);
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
    throw InputError(
        path + ": no nhms closed-loop run in this LCM log (" +
        std::to_string(out.assembled.sensors) + " messages on " + channels.sensor + ", " +
        std::to_string(out.assembled.controller_states) + " on " + channels.controller_state +
        ", " + std::to_string(out.events) + " events in all" +
        (out.undecodable > 0 ? "; " + std::to_string(out.undecodable) +
                                   " undecodable skipped, the first: " + out.first_undecodable
                             : std::string()) +
        ")");
  }
  return out;
}

}  // namespace nhms
