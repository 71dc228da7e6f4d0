#pragma once
// A setpoint offered to the setpoint scenario, and the answer its sender waits for
// (setpoint_answer_t on NHMS_SETPOINT_ANSWER, docs/interfaces.md): whoever follows setpoints
// (nhms-ctrl's ControlResponder, nhms-sim's ReferencePublisher) answers each one at once.

#include <string>

#include "nhms/control/scenario.h"
#include "nhms/transport/messages.h"

namespace nhms {

// Offers setpoint.position to `scenario` (which takes it or refuses and counts it) and returns
// the answer; `answered_by` names the answering process in it.
setpoint_answer_t OfferSetpoint(SetpointScenario& scenario, const setpoint_t& setpoint,
                                const std::string& answered_by);

}  // namespace nhms
