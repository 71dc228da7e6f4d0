#pragma once
// The one check that a sim publishes on a loop's channels already (docs/interfaces.md,
// isolation): nhms-sim makes it before its first sensor message, nhms-run before it starts its
// controller. A newcomer is refused; the live pair goes on.

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "nhms/transport/messages.h"
#include "nhms/transport/transport.h"

namespace nhms {

// How long each listens: 20 of a sim's periods at 200 Hz (a lockstep sim waiting for its
// controller repeats every 10 ms).
inline constexpr std::chrono::milliseconds kListenForAnotherSim{100};

// The first sensor message on `channel` within `listen` (wall time) of a sim that is not
// `is_own`, authentic or not: another run's sim signs with another key, and its channels are
// taken all the same. nullopt: none heard.
std::optional<sensor_t> HearAnotherSim(Transport& transport, const std::string& channel,
                                       const std::function<bool(const sensor_t&)>& is_own,
                                       std::chrono::milliseconds listen = kListenForAnotherSim);

// "NHMS_SENSOR: another sim publishes there (session ..., paired with the controller ...)",
// for the refusal its caller completes with what it will not do.
std::string DescribeLiveSim(const std::string& channel, const sensor_t& other);

}  // namespace nhms
