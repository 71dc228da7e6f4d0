#include "nhms/transport/messages.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "nhms/core/command_fields.h"
#include "nhms/core/controller_state_fields.h"
#include "nhms/core/plant_state_fields.h"
#include "nhms/core/sensor_fields.h"

namespace nhms {
namespace {

// One estimate's value(s), between ControllerState's std::array and the message's C array.
void CopyValue(double& to, double from) { to = from; }
template <std::size_t N>
void CopyValue(double (&to)[N], const std::array<double, N>& from) {
  std::copy(from.begin(), from.end(), to);
}
template <std::size_t N>
void CopyValue(std::array<double, N>& to, const double (&from)[N]) {
  std::copy(from, from + N, to.begin());
}

// A quantity two structs share by name (core/*_fields.h), from the second to the first.
const auto kCopy = [](const char* /*name*/, double& to, double from) { to = from; };

const auto kCopyEstimate = [](const char* /*name*/, const char* /*unit*/, auto& to,
                              const auto& from) { CopyValue(to, from); };

}  // namespace

std::int64_t ToUtime(double t_s) { return std::llround(t_s * 1e6); }

sensor_t ToSensorMessage(const SensorSample& sample, std::int64_t seq) {
  sensor_t message{};
  message.utime = ToUtime(sample.t);
  message.seq = seq;
  message.t = sample.t;
  ForEachSensorQuantity(kCopy, message, sample);
  return message;
}

SensorSample ToSensorSample(const sensor_t& message) {
  SensorSample sample;
  sample.t = message.t;
  ForEachSensorQuantity(kCopy, sample, message);
  return sample;
}

command_t ToCommandMessage(const ControlOutput& output, const sensor_t& answered,
                           const std::string& controller, std::int64_t controller_session) {
  command_t message{};
  message.utime = answered.utime;
  message.seq = answered.seq;
  message.controller_session = controller_session;
  message.sim_session = answered.sim_session;
  ForEachControlOutput(kCopy, message, output);
  message.controller = controller;
  return message;
}

ControlOutput ToControlOutput(const command_t& message) {
  ControlOutput output;
  ForEachControlOutput(kCopy, output, message);
  return output;
}

controller_state_t ToControllerStateMessage(const ControllerState& state, std::int64_t seq,
                                            const std::string& controller) {
  controller_state_t message{};
  message.utime = ToUtime(state.t);
  message.seq = seq;
  message.t = state.t;
  message.controller = controller;
  message.y_r = state.reference.y;
  message.dy_r = state.reference.dy;
  message.ddy_r = state.reference.ddy;
  ForEachControllerEstimate(kCopyEstimate, message, state);
  message.p_l_desired = state.p_l_desired;
  message.u = state.u;
  message.setpoints_refused = state.setpoints_refused;
  return message;
}

ControllerState ToControllerState(const controller_state_t& message) {
  ControllerState state;
  state.t = message.t;
  state.reference.y = message.y_r;
  state.reference.dy = message.dy_r;
  state.reference.ddy = message.ddy_r;
  ForEachControllerEstimate(kCopyEstimate, state, message);
  state.p_l_desired = message.p_l_desired;
  state.u = message.u;
  state.setpoints_refused = static_cast<long>(message.setpoints_refused);
  return state;
}

plant_state_t ToPlantStateMessage(const PlantState& state, std::int64_t seq) {
  plant_state_t message{};
  message.utime = ToUtime(state.t);
  message.seq = seq;
  message.t = state.t;
  ForEachPlantStateQuantity(kCopy, message, state);
  return message;
}

PlantState ToPlantState(const plant_state_t& message) {
  PlantState state;
  state.t = message.t;
  ForEachPlantStateQuantity(kCopy, state, message);
  return state;
}

reference_t ToReferenceMessage(const Reference& reference, double t, std::int64_t seq,
                               std::int64_t sim_session, const std::string& scenario) {
  reference_t message{};
  message.utime = ToUtime(t);
  message.seq = seq;
  message.t = t;
  message.scenario = scenario;
  message.y_r = reference.y;
  message.dy_r = reference.dy;
  message.ddy_r = reference.ddy;
  message.d3y_r = reference.higher[0];
  message.d4y_r = reference.higher[1];
  message.d5y_r = reference.higher[2];
  message.sim_session = sim_session;
  return message;
}

Reference ToReference(const reference_t& message) {
  return {message.y_r, message.dy_r, message.ddy_r, {message.d3y_r, message.d4y_r, message.d5y_r}};
}

namespace {

// Each type's fingerprint and name.
class FingerprintTable {
 public:
  template <class Msg>
  void Visit(std::string_view name) {
    types_.emplace_back(Msg::getHash(), name);
  }
  std::string_view NameOf(std::int64_t fingerprint) const {
    for (const auto& [hash, name] : types_) {
      if (hash == fingerprint) return name;
    }
    return {};
  }

 private:
  std::vector<std::pair<std::int64_t, std::string_view>> types_;
};

}  // namespace

std::string_view IdentifyMessageType(const void* data, int size) {
  if (size < 8) return {};
  std::int64_t fingerprint = 0;
  if (__int64_t_decode_array(data, 0, size, &fingerprint, 1) != 8) return {};
  static const FingerprintTable kTypes = [] {
    FingerprintTable table;
    ForEachMessageType(table);
    return table;
  }();
  return kTypes.NameOf(fingerprint);
}

}  // namespace nhms
