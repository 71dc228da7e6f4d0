#pragma once
// Between the C++ signals of plant and controller and the nhms LCM messages. Every field is
// carried as is (doubles bit for bit); utime is the simulation time rounded to the microsecond,
// the exact time travels in the messages' t.

#include <cstdint>
#include <string>
#include <string_view>

#include "nhms/command_t.hpp"
#include "nhms/controller_state_t.hpp"
#include "nhms/core/signals.h"
#include "nhms/plant_state_t.hpp"
#include "nhms/reference_t.hpp"
#include "nhms/sensor_t.hpp"
#include "nhms/setpoint_answer_t.hpp"
#include "nhms/setpoint_t.hpp"
#include "nhms/sim_status_t.hpp"

namespace nhms {

struct PlantState;       // plant/plant.h
struct ControllerState;  // control/controller.h
struct Reference;        // control/trajectory.h

// Simulation time in s to LCM's utime in us, rounded to nearest.
std::int64_t ToUtime(double t_s);

sensor_t ToSensorMessage(const SensorSample& sample, std::int64_t seq);
SensorSample ToSensorSample(const sensor_t& message);

// The answer to `answered`: echoes its utime, seq and sim_session. controller_session: the
// answering controller's (session_id.h); 0 where no process publishes it (in-process logs).
command_t ToCommandMessage(const ControlOutput& output, const sensor_t& answered,
                           const std::string& controller, std::int64_t controller_session = 0);
ControlOutput ToControlOutput(const command_t& message);

// seq: of the sensor message the controller answered with this update.
controller_state_t ToControllerStateMessage(const ControllerState& state, std::int64_t seq,
                                            const std::string& controller);
ControllerState ToControllerState(const controller_state_t& message);

// seq: of the sensor message sampled at the same time.
plant_state_t ToPlantStateMessage(const PlantState& state, std::int64_t seq);
PlantState ToPlantState(const plant_state_t& message);

// The reference a controller tracks at t (s) for sensor message `seq` of the sim `sim_session`.
reference_t ToReferenceMessage(const Reference& reference, double t, std::int64_t seq,
                               std::int64_t sim_session, const std::string& scenario);
Reference ToReference(const reference_t& message);

// Every nhms message type, once, for whatever must know them all (IdentifyMessageType, the
// monitors' DecodeMessageFields, the fuzz target): calls visitor.Visit<Msg>(name) for each, name
// as lcm-spy shows it.
template <class Visitor>
void ForEachMessageType(Visitor& visitor) {
  visitor.template Visit<sensor_t>("nhms.sensor_t");
  visitor.template Visit<command_t>("nhms.command_t");
  visitor.template Visit<controller_state_t>("nhms.controller_state_t");
  visitor.template Visit<plant_state_t>("nhms.plant_state_t");
  visitor.template Visit<sim_status_t>("nhms.sim_status_t");
  visitor.template Visit<setpoint_t>("nhms.setpoint_t");
  visitor.template Visit<setpoint_answer_t>("nhms.setpoint_answer_t");
  visitor.template Visit<reference_t>("nhms.reference_t");
}

// The nhms type an encoded LCM message carries, told by its fingerprint (the first 8 bytes), as
// lcm-spy tells it: "nhms.sensor_t", ..., or "" when it is none of them.
std::string_view IdentifyMessageType(const void* data, int size);

}  // namespace nhms
