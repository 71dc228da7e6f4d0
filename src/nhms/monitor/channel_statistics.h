#pragma once
// What nhms-spy knows about each channel it hears: the type told by the fingerprint, how many
// messages came and how many did not decode, and the rate and period jitter of their arrivals
// over a sliding window of wall-clock time. The newest bytes are kept for the field view.

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "nhms/transport/channel_names.h"

namespace nhms {

struct ChannelSnapshot {
  std::string channel;
  std::string type;        // "nhms.sensor_t", ...; "?" when the newest message is none of them
  std::int64_t count = 0;  // messages received
  std::int64_t undecodable = 0;  // of those: unknown fingerprint, bytes that do not decode, or
                                 // a type other than the one the project channel carries
  // Over the periods (times between consecutive arrivals) that end within the window:
  double rate_hz = 0;                // 1 / mean period; 0 without a period in the window
  double period_ms = 0;              // mean period
  double jitter_ms = 0;              // standard deviation of the period (0 with fewer than two)
  std::vector<std::uint8_t> latest;  // the newest message, as received
};

class ChannelStatistics {
 public:
  // window_s: the sliding window for rate and jitter, s (> 0). `project`: the channels whose
  // type is known in advance, so a message of another type on one of them counts as undecodable.
  explicit ChannelStatistics(double window_s, const ChannelNames& project = ChannelNames());

  // One message; receive_utime: wall clock at receipt, us, non-decreasing per channel.
  void Add(const std::string& channel, const std::uint8_t* data, int size,
           std::int64_t receive_utime);

  // Every channel heard so far, by name, with rate and jitter over (now - window, now].
  std::vector<ChannelSnapshot> Snapshot(std::int64_t now_utime) const;

 private:
  struct Channel {
    std::string type;
    std::int64_t count = 0;
    std::int64_t undecodable = 0;
    std::deque<std::int64_t> arrivals;  // receive_utime within the window and the one before
                                        // it, oldest first
    std::vector<std::uint8_t> latest;
  };

  std::int64_t window_us_;
  std::map<std::string, std::string> expected_types_;  // project channel -> type
  std::map<std::string, Channel> channels_;
};

}  // namespace nhms
