#include "control/control_node.h"

#include <cmath>
#include <sstream>

#include "control/controller_factory.h"
#include "core/errors.h"

namespace nhms {

ControlNode::ControlNode(std::unique_ptr<Scenario> scenario, std::unique_ptr<Controller> controller,
                         double period_s, double bessel_cutoff_rad_s)
    : scenario_(std::move(scenario)),
      controller_(std::move(controller)),
      trajectory_(bessel_cutoff_rad_s, period_s),
      period_(period_s) {
  Reset();
}

void ControlNode::Reset() {
  trajectory_.Reset();
  controller_->Reset();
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
  // The scenario is read at t_k to the microsecond, the resolution of LCM's utime, so a
  // step at t = 4 s falls on the same sample whether t came from the plant or a message.
  trajectory_.Step(scenario_->RawReference(std::round(sensor.t * 1e6) * 1e-6));
  return out;
}

std::unique_ptr<ControlNode> MakeControlNode(const std::string& controller,
                                             const std::string& scenario,
                                             const ControllerConfig& config) {
  return std::make_unique<ControlNode>(MakeScenario(scenario), MakeController(controller, config),
                                       config.PeriodOf(controller), config.bessel_cutoff);
}

}  // namespace nhms
