#pragma once
// nhms-spy's view as text: one row per channel (type, count, undecodable, rate, period, jitter)
// and the latest decoded fields of the selected channel below.

#include <string>
#include <vector>

#include "nhms/monitor/channel_statistics.h"

namespace nhms {

struct SpyView {
  std::string url;         // the LCM url listened on
  std::string subscribed;  // the channel regex, e.g. ".*" or "NHMS_.*"
  double elapsed_s = 0;    // since the spy started
  double window_s = 0;     // of rate and jitter
  std::string selected;    // channel whose fields are shown; "" for none
};

// Lines end in '\n'; the caller adds terminal control codes if it refreshes in place.
std::string RenderSpyTable(const SpyView& view, const std::vector<ChannelSnapshot>& channels);

}  // namespace nhms
