#include "nhms/nodes/control_node.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <sstream>

#include "nhms/control/controller_registry.h"
#include "nhms/core/command_fields.h"
#include "nhms/core/controller_state_fields.h"
#include "nhms/core/errors.h"
#include "nhms/core/sensor_fields.h"

namespace nhms {
namespace {

bool IsFinite(double x) { return std::isfinite(x); }
template <std::size_t N>
bool IsFinite(const std::array<double, N>& xs) {
  return std::all_of(xs.begin(), xs.end(), [](double x) { return std::isfinite(x); });
}

bool IsFinite(const ControllerState& s) {
  bool finite = IsFinite(s.reference.y) && IsFinite(s.reference.dy) && IsFinite(s.reference.ddy) &&
                IsFinite(s.p_l_desired) && IsFinite(s.u);
  ForEachControllerEstimate([&](const char* /*name*/, const char* /*unit*/,
                                const auto& value) { finite = finite && IsFinite(value); },
                            s);
  return finite;
}

bool IsFinite(const SensorSample& s) {
  bool finite = IsFinite(s.t);
  ForEachSensorQuantity([&](const char* /*name*/, double x) { finite = finite && IsFinite(x); }, s);
  return finite;
}

bool IsFinite(const ControlOutput& out) {
  bool finite = true;
  ForEachControlOutput([&](const char* /*name*/, double x) { finite = finite && IsFinite(x); },
                       out);
  return finite;
}

void Print(std::ostream& out, double x, const char* unit) { out << x << " " << unit; }
template <std::size_t N>
void Print(std::ostream& out, const std::array<double, N>& xs, const char* unit) {
  out << "[";
  for (std::size_t i = 0; i < N; ++i) out << (i == 0 ? "" : ", ") << xs[i];
  out << "] (" << unit << ")";
}

// One line: what a person needs to see why the state ran away.
std::string Describe(const ControllerState& s) {
  std::ostringstream out;
  out.precision(6);
  out << "t = " << s.t << " s: y_r = " << s.reference.y << " m";
  ForEachControllerEstimate(
      [&](const char* name, const char* unit, const auto& value) {
        out << ", " << name << " = ";
        Print(out, value, unit);
      },
      s);
  out << ", p_l_desired = " << s.p_l_desired << " Pa, u = " << s.u << " V";
  return out.str();
}

}  // namespace

ControlNode::ControlNode(std::unique_ptr<Scenario> scenario, std::unique_ptr<Controller> controller,
                         double period_s, double bessel_cutoff_rad_s)
    : reference_(std::move(scenario), period_s, bessel_cutoff_rad_s),
      controller_(std::move(controller)),
      period_(period_s) {
  Reset();
}

void ControlNode::Reset() {
  reference_.Reset();
  tracked_ = Reference{};
  controller_->Reset();
  state_ = controller_->state();
  state_.setpoints_refused = setpoint_scenario() != nullptr ? setpoint_scenario()->refused() : 0;
  ops_ = OpCount{};
  counted_ = 0;
}

OpsPerUpdate ControlNode::ops_per_update() const {
  if (counted_ == 0) return {};
  const double n = static_cast<double>(counted_);
  return {ops_.mul_div / n, ops_.add_sub / n, ops_.functions / n};
}

ControlOutput ControlNode::Step(const SensorSample& sensor) {
  if (!IsFinite(sensor)) {
    std::ostringstream what;
    what << "sensor sample at t = " << sensor.t << " s is not finite (";
    const char* separator = "";
    ForEachSensorQuantity(
        [&](const char* name, double x) {
          what << separator << name << " = " << x;
          separator = ", ";
        },
        sensor);
    what << ")";
    throw InputError(what.str());
  }
  const Reference reference = reference_.current();
  ControlOutput out;
  if (count_ops_) {
    const OpCount before = op_count_tally;
    out = controller_->CountedUpdate(sensor, reference);
    ops_ +=
        OpCount{op_count_tally.mul_div - before.mul_div, op_count_tally.add_sub - before.add_sub,
                op_count_tally.functions - before.functions};
    ++counted_;
  } else {
    out = controller_->Update(sensor, reference);
  }
  if (!(IsFinite(out) && IsFinite(controller_->state()))) {
    std::ostringstream what;
    what << "controller " << controller_->name() << " went non-finite at t = " << sensor.t
         << " s (u = " << out.u << " V, p_l_desired = " << out.p_l_desired
         << " Pa); last finite state at " << Describe(state_);
    throw RuntimeFault(what.str());
  }
  state_ = controller_->state();
  state_.setpoints_refused = setpoint_scenario() != nullptr ? setpoint_scenario()->refused() : 0;
  tracked_ = reference;
  reference_.Advance(sensor.t);
  return out;
}

ScenarioLimits ScenarioLimitsOf(const ControllerConfig& config) {
  ScenarioLimits limits;
  limits.period_s = config.period;
  limits.setpoint_limit_m = config.setpoint.limit();
  return limits;
}

std::unique_ptr<ControlNode> MakeControlNode(const std::string& controller,
                                             const std::string& scenario,
                                             const ControllerConfig& config) {
  return std::make_unique<ControlNode>(MakeScenario(scenario, ScenarioLimitsOf(config)),
                                       MakeController(controller, config),
                                       config.PeriodOf(controller), config.bessel_cutoff);
}

}  // namespace nhms
