#include "nhms/nodes/setpoint_answer.h"

namespace nhms {

setpoint_answer_t OfferSetpoint(SetpointScenario& scenario, const setpoint_t& setpoint,
                                const std::string& answered_by) {
  setpoint_answer_t answer{};
  answer.utime = setpoint.utime;
  answer.position = setpoint.position;
  answer.refusal = scenario.Refusal(setpoint.position);
  answer.taken = scenario.Offer(setpoint.position);
  answer.limit = scenario.limit();
  answer.answered_by = answered_by;
  return answer;
}

}  // namespace nhms
