#include "nhms/monitor/message_fields.h"

#include <cinttypes>
#include <cstddef>
#include <string>
#include <string_view>

#include "nhms/core/controller_state_fields.h"
#include "nhms/core/message_text.h"
#include "nhms/transport/decode_exactly.h"
#include "nhms/transport/messages.h"

namespace nhms {
namespace {

class FieldList {
 public:
  FieldList& Add(const char* name, std::int64_t value) {
    fields_.push_back({name, std::to_string(value)});
    return *this;
  }
  FieldList& Add(const char* name, double value) {
    fields_.push_back({name, FormatNumber(value, 6)});
    return *this;
  }
  FieldList& Add(const char* name, const std::string& value) {
    fields_.push_back({name, "\"" + value + "\""});
    return *this;
  }
  FieldList& Add(const char* name, bool value) {
    fields_.push_back({name, value ? "true" : "false"});
    return *this;
  }
  // The controller's estimates, by the one list of them (core/controller_state_fields.h).
  FieldList& AddEstimates(const controller_state_t& m) {
    ForEachControllerEstimate(
        [this](const char* name, const char* /*unit*/, const auto& value) {
          AddValue(name, value);
        },
        m);
    return *this;
  }
  std::vector<MessageField> Take() { return std::move(fields_); }

 private:
  void AddValue(const char* name, double value) { Add(name, value); }
  template <std::size_t N>
  void AddValue(const char* name, const double (&values)[N]) {
    for (std::size_t i = 0; i < N; ++i) {
      Add((std::string(name) + "[" + std::to_string(i) + "]").c_str(), values[i]);
    }
  }

  std::vector<MessageField> fields_;
};

std::vector<MessageField> Fields(const sensor_t& m) {
  return FieldList()
      .Add("utime", m.utime).Add("seq", m.seq).Add("t", m.t).Add("y", m.y).Add("v", m.v)
      .Add("p_a", m.p_a).Add("p_b", m.p_b)
      .Add("sim_session", m.sim_session).Add("controller_session", m.controller_session)
      .Take();
}

std::vector<MessageField> Fields(const command_t& m) {
  return FieldList()
      .Add("utime", m.utime).Add("seq", m.seq).Add("u", m.u).Add("p_l_desired", m.p_l_desired)
      .Add("controller", m.controller).Add("controller_session", m.controller_session)
      .Add("sim_session", m.sim_session)
      .Take();
}

std::vector<MessageField> Fields(const controller_state_t& m) {
  return FieldList()
      .Add("utime", m.utime).Add("seq", m.seq).Add("t", m.t).Add("controller", m.controller)
      .Add("y_r", m.y_r).Add("dy_r", m.dy_r).Add("ddy_r", m.ddy_r).AddEstimates(m)
      .Add("p_l_desired", m.p_l_desired).Add("u", m.u).Add("setpoints_refused", m.setpoints_refused)
      .Add("controller_session", m.controller_session)
      .Add("sim_session", m.sim_session).Add("sensors_other_sim", m.sensors_other_sim)
      .Take();
}

std::vector<MessageField> Fields(const plant_state_t& m) {
  return FieldList()
      .Add("utime", m.utime).Add("seq", m.seq).Add("t", m.t).Add("y", m.y).Add("v", m.v)
      .Add("z", m.z).Add("x_v", m.x_v).Add("w_v", m.w_v).Add("p_a", m.p_a).Add("p_b", m.p_b)
      .Add("f_friction", m.f_friction).Add("f_hydraulic", m.f_hydraulic)
      .Take();
}

std::vector<MessageField> Fields(const sim_status_t& m) {
  return FieldList()
      .Add("utime", m.utime).Add("mode", m.mode)
      .Add("ideal_inner_loop", static_cast<bool>(m.ideal_inner_loop))
      .Add("finished", static_cast<bool>(m.finished)).Add("steps", m.steps)
      .Add("sensors_sent", m.sensors_sent).Add("sensor_repeats", m.sensor_repeats)
      .Add("commands_received", m.commands_received).Add("commands_applied", m.commands_applied)
      .Add("commands_late", m.commands_late).Add("commands_missing", m.commands_missing)
      .Add("commands_stale", m.commands_stale)
      .Add("commands_out_of_order", m.commands_out_of_order)
      .Add("commands_foreign", m.commands_foreign)
      .Add("commands_non_finite", m.commands_non_finite)
      .Add("commands_out_of_range", m.commands_out_of_range)
      .Add("commands_undecodable", m.commands_undecodable)
      .Add("watchdog_active", static_cast<bool>(m.watchdog_active))
      .Add("watchdog_trips", m.watchdog_trips).Add("u_applied", m.u_applied)
      .Add("p_l_applied", m.p_l_applied).Add("realtime_factor", m.realtime_factor)
      .Add("sim_session", m.sim_session).Add("controller_session", m.controller_session)
      .Add("commands_unpaired", m.commands_unpaired)
      .Add("unpaired_controller", m.unpaired_controller)
      .Add("commands_for_other_sim", m.commands_for_other_sim)
      .Add("sensors_other_sim", m.sensors_other_sim).Add("u_max", m.u_max)
      .Add("stroke", m.stroke).Add("control_period", m.control_period)
      .Take();
}

std::vector<MessageField> Fields(const reference_t& m) {
  return FieldList()
      .Add("utime", m.utime).Add("seq", m.seq).Add("t", m.t).Add("scenario", m.scenario)
      .Add("y_r", m.y_r).Add("dy_r", m.dy_r).Add("ddy_r", m.ddy_r).Add("d3y_r", m.d3y_r)
      .Add("d4y_r", m.d4y_r).Add("d5y_r", m.d5y_r).Add("sim_session", m.sim_session)
      .Take();
}

std::vector<MessageField> Fields(const setpoint_t& m) {
  return FieldList().Add("utime", m.utime).Add("position", m.position).Take();
}

template <class Msg>
std::optional<std::vector<MessageField>> DecodeAs(const std::uint8_t* data, int size) {
  Msg message{};
  if (!DecodeExactly(message, data, size)) return std::nullopt;
  return Fields(message);
}

}  // namespace

std::optional<std::vector<MessageField>> DecodeMessageFields(const std::uint8_t* data, int size) {
  const std::string_view type = IdentifyMessageType(data, size);
  if (type == "nhms.sensor_t") return DecodeAs<sensor_t>(data, size);
  if (type == "nhms.command_t") return DecodeAs<command_t>(data, size);
  if (type == "nhms.controller_state_t") return DecodeAs<controller_state_t>(data, size);
  if (type == "nhms.plant_state_t") return DecodeAs<plant_state_t>(data, size);
  if (type == "nhms.sim_status_t") return DecodeAs<sim_status_t>(data, size);
  if (type == "nhms.setpoint_t") return DecodeAs<setpoint_t>(data, size);
  if (type == "nhms.reference_t") return DecodeAs<reference_t>(data, size);
  return std::nullopt;
}

}  // namespace nhms
