#include "nhms/nodes/control_node.h"

#include <cmath>
#include <sstream>

#include "nhms/control/controller_factory.h"
#include "nhms/core/errors.h"

namespace nhms {
namespace {

bool IsFinite(const ControllerState& s) {
  const double values[] = {s.reference.y, s.reference.dy, s.reference.ddy, s.z1, s.z2,
                           s.theta_hat[0], s.theta_hat[1], s.rho_hat, s.beta0_hat, s.beta1_hat,
                           s.zf0_hat, s.zf1_hat, s.p_l_desired, s.u};
  for (const double x : values) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// One line: what a person needs to see why the state ran away.
std::string Describe(const ControllerState& s) {
  std::ostringstream out;
  out.precision(6);
  out << "t = " << s.t << " s: y_r = " << s.reference.y << " m, z1 = " << s.z1
      << " m, z2 = " << s.z2 << " m/s, theta_hat = [" << s.theta_hat[0] << ", " << s.theta_hat[1]
      << "], rho_hat = " << s.rho_hat << " kg/m^2, beta0_hat = " << s.beta0_hat
      << ", beta1_hat = " << s.beta1_hat << ", zf0_hat = " << s.zf0_hat
      << " m, zf1_hat = " << s.zf1_hat << " m, p_l_desired = " << s.p_l_desired
      << " Pa, u = " << s.u << " V";
  return out.str();
}

}  // namespace

ControlNode::ControlNode(std::unique_ptr<Scenario> scenario, std::unique_ptr<Controller> controller,
                         double period_s, double bessel_cutoff_rad_s)
    : scenario_(std::move(scenario)),
      setpoints_(dynamic_cast<SetpointScenario*>(scenario_.get())),
      controller_(std::move(controller)),
      trajectory_(bessel_cutoff_rad_s, period_s),
      period_(period_s) {
  Reset();
}

void ControlNode::Reset() {
  trajectory_.Reset();
  controller_->Reset();
  state_ = controller_->state();
  state_.setpoints_refused = setpoints_ != nullptr ? setpoints_->refused() : 0;
  ops_ = OpCount{};
  counted_ = 0;
}

OpsPerUpdate ControlNode::ops_per_update() const {
  if (counted_ == 0) return {};
  const double n = static_cast<double>(counted_);
  return {ops_.mul_div / n, ops_.add_sub / n, ops_.functions / n};
}

ControlOutput ControlNode::Step(const SensorSample& sensor) {
  if (!(std::isfinite(sensor.t) && std::isfinite(sensor.y) && std::isfinite(sensor.v) &&
        std::isfinite(sensor.p_a) && std::isfinite(sensor.p_b))) {
    std::ostringstream what;
    what << "sensor sample at t = " << sensor.t << " s is not finite (y = " << sensor.y
         << ", v = " << sensor.v << ", p_a = " << sensor.p_a << ", p_b = " << sensor.p_b << ")";
    throw InputError(what.str());
  }
  ControlOutput out;
  if (count_ops_) {
    const OpCount before = op_count_tally;
    out = controller_->CountedUpdate(sensor, trajectory_.output());
    ops_ += OpCount{op_count_tally.mul_div - before.mul_div, op_count_tally.add_sub - before.add_sub,
                    op_count_tally.functions - before.functions};
    ++counted_;
  } else {
    out = controller_->Update(sensor, trajectory_.output());
  }
  if (!(std::isfinite(out.u) && std::isfinite(out.p_l_desired) && IsFinite(controller_->state()))) {
    std::ostringstream what;
    what << "controller " << controller_->name() << " went non-finite at t = " << sensor.t
         << " s (u = " << out.u << " V, p_l_desired = " << out.p_l_desired
         << " Pa); last finite state at " << Describe(state_);
    throw RuntimeFault(what.str());
  }
  state_ = controller_->state();
  state_.setpoints_refused = setpoints_ != nullptr ? setpoints_->refused() : 0;
  // The scenario is read at t_k to the microsecond, the resolution of LCM's utime, so a
  // step at t = 4 s falls on the same sample whether t came from the plant or a message.
  trajectory_.Step(scenario_->RawReference(std::round(sensor.t * 1e6) * 1e-6));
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
