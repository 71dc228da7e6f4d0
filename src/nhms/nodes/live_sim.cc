#include "nhms/nodes/live_sim.h"

#include "nhms/transport/session_id.h"
#include "nhms/transport/subscription.h"

namespace nhms {

std::optional<sensor_t> HearAnotherSim(Transport& transport, const std::string& channel,
                                       const std::function<bool(const sensor_t&)>& is_own,
                                       std::chrono::milliseconds listen) {
  std::optional<sensor_t> other;
  const auto heard = [&](const sensor_t& m) {
    if (!other && !is_own(m)) other = m;
  };
  Subscription<sensor_t> live(transport, channel, heard);
  live.OnUnauthenticated([&](const std::string&, const sensor_t& m) { heard(m); });
  transport.HandleUntil([&] { return other.has_value(); }, listen);
  return other;
}

std::string DescribeLiveSim(const std::string& channel, const sensor_t& other) {
  return channel + ": another sim publishes there (" + DescribeSession(other.sim_session) +
         (other.controller_session != 0
              ? ", paired with the controller " + DescribeSession(other.controller_session)
              : std::string(", no controller")) +
         ")";
}

}  // namespace nhms
