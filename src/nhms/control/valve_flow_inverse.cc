#include "nhms/control/valve_flow_inverse.h"

#include <algorithm>
#include <cmath>

#include "nhms/control/op_count.h"

namespace nhms {

// Where |p_L| nears p_S the valve's flow per volt goes to zero and its inverse to infinity:
// below 1 % of p_S across the lands the inverse holds the flow per volt there (the PID's clamp
// bounds the sum anyway).
constexpr double kMinDropShare = 0.01;

ValveFlowInverse::ValveFlowInverse(const HydraulicDesign& design)
    : design_(design),
      compliance_(design.volume / (2 * design.bulk_modulus)),
      volts_per_flow_(design.u_max * std::sqrt(2.0) / design.flow_gain),
      min_drop_(kMinDropShare * design.supply_pressure) {}

template <typename S>
S ValveFlowInverse::Voltage(const S& velocity, const S& p_l_rate, const S& p_l) const {
  using std::sqrt;
  const S flow = design_.area * velocity + compliance_ * p_l_rate + design_.leakage * p_l;
  // Flow into chamber A (x > 0) drops p_S - p_L across the lands, out of it p_S + p_L.
  const S drop = flow >= 0.0 ? design_.supply_pressure - p_l : design_.supply_pressure + p_l;
  return volts_per_flow_ * flow / sqrt(std::max<S>(drop, min_drop_));
}

template double ValveFlowInverse::Voltage(const double&, const double&, const double&) const;
template CountingScalar ValveFlowInverse::Voltage(const CountingScalar&, const CountingScalar&,
                                                  const CountingScalar&) const;

}  // namespace nhms
