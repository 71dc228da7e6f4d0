#include "nhms/monitor/channel_statistics.h"

#include <cmath>

#include "nhms/core/errors.h"
#include "nhms/monitor/message_fields.h"
#include "nhms/transport/messages.h"

namespace nhms {

ChannelStatistics::ChannelStatistics(double window_s, const ChannelNames& project)
    : window_us_(std::llround(window_s * 1e6)) {
  if (!(window_s > 0) || !std::isfinite(window_s)) {
    throw InputError("rate window must be a positive number of seconds (got " +
                     std::to_string(window_s) + ")");
  }
  expected_types_ = {{project.sensor, "nhms.sensor_t"},
                     {project.command, "nhms.command_t"},
                     {project.controller_state, "nhms.controller_state_t"},
                     {project.plant_state, "nhms.plant_state_t"},
                     {project.sim_status, "nhms.sim_status_t"},
                     {project.setpoint, "nhms.setpoint_t"},
                     {project.setpoint_answer, "nhms.setpoint_answer_t"},
                     {project.reference, "nhms.reference_t"}};
}

void ChannelStatistics::Add(const std::string& channel, const std::uint8_t* data, int size,
                            std::int64_t receive_utime) {
  Channel& c = channels_[channel];
  ++c.count;
  const std::string_view type = IdentifyMessageType(data, size);
  c.type = type.empty() ? "?" : std::string(type);
  const auto expected = expected_types_.find(channel);
  const bool wrong_type = expected != expected_types_.end() && expected->second != c.type;
  if (type.empty() || wrong_type || !DecodeMessageFields(data, size)) ++c.undecodable;
  c.latest.assign(data, data + size);
  c.arrivals.push_back(receive_utime);
  // Keep the newest arrival before the window: it begins the window's first period.
  while (c.arrivals.size() > 1 && c.arrivals[1] <= receive_utime - window_us_) {
    c.arrivals.pop_front();
  }
}

std::vector<ChannelSnapshot> ChannelStatistics::Snapshot(std::int64_t now_utime) const {
  std::vector<ChannelSnapshot> out;
  out.reserve(channels_.size());
  for (const auto& [name, c] : channels_) {
    ChannelSnapshot s;
    s.channel = name;
    s.type = c.type;
    s.count = c.count;
    s.undecodable = c.undecodable;
    s.latest = c.latest;
    // The periods that end in (now - window, now], so a channel slower than the window still
    // shows its rate while its messages keep coming.
    std::vector<double> periods_ms;
    for (std::size_t i = 1; i < c.arrivals.size(); ++i) {
      const std::int64_t t = c.arrivals[i];
      if (t <= now_utime - window_us_ || t > now_utime) continue;
      periods_ms.push_back((t - c.arrivals[i - 1]) * 1e-3);
    }
    if (!periods_ms.empty()) {
      double sum = 0;
      for (const double p : periods_ms) sum += p;
      const double n = static_cast<double>(periods_ms.size());
      s.period_ms = sum / n;
      double squares = 0;
      for (const double p : periods_ms) squares += (p - s.period_ms) * (p - s.period_ms);
      s.jitter_ms = periods_ms.size() >= 2 ? std::sqrt(squares / (n - 1)) : 0.0;
      s.rate_hz = s.period_ms > 0 ? 1e3 / s.period_ms : 0.0;
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace nhms
