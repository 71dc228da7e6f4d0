#include "nhms/analysis/valve_inverse_feedforward.h"

namespace nhms {

ValveInverseFeedforward::ValveInverseFeedforward(const ControllerConfig& config)
    : inverse_(config.hydraulics),
      area_(config.hydraulics.area),
      leakage_(config.hydraulics.leakage) {}

double ValveInverseFeedforward::Voltage(double v, double p_l_desired_rate, double p_l) const {
  return inverse_.Voltage<double>(v, p_l_desired_rate, p_l);
}

ValveInverseFeedforward::Linear ValveInverseFeedforward::LinearAbout(double v, double p_l) const {
  // The law is linear in dp_Ld/dt while the flow keeps its sign: a step of that sign is exact.
  const double base = Voltage(v, 0, p_l);
  const double rate_step = (area_ * v + leakage_ * p_l >= 0 ? 1.0 : -1.0) * 1e-3;  // Pa/s
  constexpr double kPressureStep = 1e3;  // Pa, the law is smooth in p_L away from p_S
  return {(Voltage(v, rate_step, p_l) - base) / rate_step,
          (Voltage(v, 0, p_l + kPressureStep) - Voltage(v, 0, p_l - kPressureStep)) /
              (2 * kPressureStep)};
}

}  // namespace nhms
