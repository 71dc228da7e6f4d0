#include "nhms/monitor/spy_table.h"

#include <algorithm>
#include <cinttypes>
#include <cstdarg>
#include <cstdio>

#include "nhms/monitor/message_fields.h"

namespace nhms {
namespace {

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* format, ...) {
  char line[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof(line), format, args);
  va_end(args);
  return line;
}

}  // namespace

std::string RenderSpyTable(const SpyView& view, const std::vector<ChannelSnapshot>& channels) {
  std::size_t channel_width = 7;  // "channel"
  for (const ChannelSnapshot& c : channels)
    channel_width = std::max(channel_width, c.channel.size());
  const int cw = static_cast<int>(channel_width);

  std::string out = Format("nhms-spy  %s  channels %s  %.1f s\n", view.url.c_str(),
                           view.subscribed.c_str(), view.elapsed_s);
  out += Format("  %-*s %-24s %9s %6s %9s %10s %10s\n", cw, "channel", "type", "count", "bad",
                "rate[Hz]", "period[ms]", "jitter[ms]");
  for (const ChannelSnapshot& c : channels) {
    out += Format("%c %-*s %-24s %9" PRId64 " %6" PRId64 " %9.1f %10.3f %10.3f\n",
                  c.channel == view.selected ? '>' : ' ', cw, c.channel.c_str(), c.type.c_str(),
                  c.count, c.undecodable, c.rate_hz, c.period_ms, c.jitter_ms);
  }
  if (channels.empty()) out += "  (no messages yet)\n";
  out += Format(
      "rate, period and jitter over the last %.3g s; jitter: standard deviation of the "
      "time between arrivals\n",
      view.window_s);

  const auto selected =
      std::find_if(channels.begin(), channels.end(),
                   [&](const ChannelSnapshot& c) { return c.channel == view.selected; });
  if (selected == channels.end()) return out;
  out += "\n" + selected->channel + " (" + selected->type + "), latest message:\n";
  const auto fields =
      DecodeMessageFields(selected->latest.data(), static_cast<int>(selected->latest.size()));
  if (!fields) {
    out += Format("  %zu bytes that do not decode as an nhms type\n", selected->latest.size());
    return out;
  }
  std::size_t name_width = 0;
  for (const MessageField& f : *fields) name_width = std::max(name_width, f.name.size());
  for (const MessageField& f : *fields) {
    out += Format("  %-*s  %s\n", static_cast<int>(name_width), f.name.c_str(), f.value.c_str());
  }
  return out;
}

}  // namespace nhms
