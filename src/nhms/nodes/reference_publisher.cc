#include "nhms/nodes/reference_publisher.h"

#include <utility>

#include "nhms/nodes/setpoint_answer.h"

namespace nhms {

ReferencePublisher::ReferencePublisher(Transport& transport, const ChannelNames& channels,
                                       std::unique_ptr<Scenario> scenario, double period_s,
                                       double bessel_cutoff_rad_s)
    : transport_(transport),
      channel_(channels.reference),
      source_(std::move(scenario), period_s, bessel_cutoff_rad_s),
      setpoints_(transport, channels.setpoint,
                 [this, answers = channels.setpoint_answer](const setpoint_t& setpoint) {
                   SetpointScenario* setpoints = source_.setpoint_scenario();
                   if (setpoints == nullptr)
                     return;  // another scenario: whoever follows setpoints answers
                   const setpoint_answer_t answer = OfferSetpoint(*setpoints, setpoint, "nhms-sim");
                   if (!answer.taken) ++refused_;
                   transport_.Publish(answers, answer);
                 }) {}

void ReferencePublisher::Publish(std::int64_t seq, double t_k, std::int64_t sim_session) {
  last_ = ToReferenceMessage(source_.current(), t_k, seq, sim_session, source_.scenario().name());
  source_.Advance(t_k);
  transport_.Publish(channel_, last_);
}

void ReferencePublisher::Repeat() { transport_.Publish(channel_, last_); }

}  // namespace nhms
