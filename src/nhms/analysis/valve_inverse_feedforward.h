#pragma once
// casc-ff's feed-forward (control/valve_flow_inverse.h) as the analysis linearises it: the flow
// the chambers need through the valve's flow per volt at the present load pressure,
//
//   u_ff = (A v + (V0 / 2 beta) dp_Ld/dt + C_l p_L) / q_u(p_L),
//
// added to the PID's voltage, with dp_Ld/dt exact; the design values are the controller config's
// (casc_ff.hydraulics), the law is casc-ff's own.

#include "nhms/control/controller_config.h"
#include "nhms/control/valve_flow_inverse.h"

namespace nhms {

class ValveInverseFeedforward {
 public:
  explicit ValveInverseFeedforward(const ControllerConfig& config);

  double Voltage(double v, double p_l_desired_rate, double p_l) const;  // V

  // The linear terms about (v, 0, p_l): du_ff = rate_gain d(dp_Ld/dt) + pressure_gain dp_L.
  struct Linear {
    double rate_gain = 0;      // V s/Pa
    double pressure_gain = 0;  // V/Pa, a feedback of the measured p_L
  };
  Linear LinearAbout(double v, double p_l) const;

 private:
  ValveFlowInverse inverse_;
  double area_, leakage_;  // m^2, m^3/(s Pa): the flow's sign about the point
};

}  // namespace nhms
