#include "nhms/analysis/valve_inverse_feedforward.h"

#include <algorithm>
#include <cmath>

namespace nhms {

ValveInverseFeedforward::ValveInverseFeedforward(const ControllerConfig& config)
    : area_(config.nominal.area),
      compliance_(1 / (2 * config.hydraulics.bulk_modulus / config.hydraulics.volume)),
      leakage_(config.hydraulics.leakage),
      flow_gain_(config.hydraulics.flow_gain),
      supply_pressure_(config.hydraulics.supply_pressure),
      u_max_(config.hydraulics.u_max) {}

double ValveInverseFeedforward::FlowPerVolt(double flow, double p_l) const {
  const double drop = std::max(supply_pressure_ - std::copysign(1.0, flow) * p_l, 0.0) / 2;
  return flow_gain_ * std::sqrt(drop) / u_max_;
}

double ValveInverseFeedforward::Voltage(double v, double p_l_desired_rate, double p_l) const {
  const double flow = area_ * v + compliance_ * p_l_desired_rate + leakage_ * p_l;
  return flow / FlowPerVolt(flow, p_l);
}

ValveInverseFeedforward::Linear ValveInverseFeedforward::LinearAbout(double v,
                                                                     double p_l) const {
  const double flow_per_volt = FlowPerVolt(area_ * v + leakage_ * p_l, p_l);
  constexpr double kPressureStep = 1e3;  // Pa, the law is smooth in p_L away from p_S
  return {compliance_ / flow_per_volt,
          (Voltage(v, 0, p_l + kPressureStep) - Voltage(v, 0, p_l - kPressureStep)) /
              (2 * kPressureStep)};
}

}  // namespace nhms
