#pragma once
// The feedforward of casc-ff (issue 13 item 5) as the analysis models it: the flow the chambers
// need, through the valve's flow per volt at the present load pressure,
//
//   u_ff = (A v + (V0 / 2 beta) dp_Ld/dt + C_l p_L) / q_u(p_L),
//   q_u(p_L) = K_v sqrt((p_S - s p_L) / 2) / u_max,   s the sign of the flow needed,
//
// added to the PID's voltage, with dp_Ld/dt exact. The design values are the controller
// config's: A of nominal_plant, the rest of nominal_hydraulics.

#include "nhms/control/controller_config.h"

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
  double FlowPerVolt(double flow, double p_l) const;  // q_u, m^3/(s V), for a flow of that sign
  double area_, compliance_, leakage_, flow_gain_, supply_pressure_, u_max_;  // compliance V0/2beta
};

}  // namespace nhms
