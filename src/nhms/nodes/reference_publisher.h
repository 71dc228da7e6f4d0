#pragma once
// The sim as the owner of the scenario (nhms-sim --scenario): the reference of each sample on
// NHMS_REFERENCE just before its sensor message, so that a controller in any LCM language has both
// when the sensor arrives and needs no trajectory filter of its own (docs/interfaces.md, outside
// controllers). With the setpoint scenario it follows NHMS_SETPOINT as nhms-ctrl would,
// answering each setpoint on NHMS_SETPOINT_ANSWER.

#include <cstdint>
#include <memory>
#include <utility>

#include "nhms/control/reference_source.h"
#include "nhms/transport/channel_names.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"
#include "nhms/transport/transport.h"

namespace nhms {

class ReferencePublisher {
 public:
  ReferencePublisher(Transport& transport, const ChannelNames& channels,
                     std::unique_ptr<Scenario> scenario, double period_s,
                     double bessel_cutoff_rad_s);

  void Reset() { source_.Reset(); }  // a new run: the filter at rest
  // Publishes the reference of sample `seq` at t_k (s) of the sim `sim_session`, then advances the
  // filter over that period.
  void Publish(std::int64_t seq, double t_k, std::int64_t sim_session);
  void Repeat();  // the last one again (a lockstep repeat of its sensor message)

  std::int64_t setpoints_refused() const { return refused_; }
  // Setpoints whose MAC did not check (subscription.h): never offered; each goes to `handler`.
  std::int64_t setpoints_unauthenticated() const { return setpoints_.unauthenticated_count(); }
  void OnUnauthenticatedSetpoint(Subscription<setpoint_t>::UnauthenticatedHandler handler) {
    setpoints_.OnUnauthenticated(std::move(handler));
  }

 private:
  Transport& transport_;
  std::string channel_;
  ReferenceSource source_;
  reference_t last_{};
  std::int64_t refused_ = 0;
  Subscription<setpoint_t> setpoints_;
};

}  // namespace nhms
