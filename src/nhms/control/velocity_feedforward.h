#pragma once
// casc's velocity feed-forward gain k_v (docs/control.md "Inner loop"): the voltage per m/s whose
// valve flow at p_L = 0 is the load flow A v, on the controller's nominal hydraulic data, so the
// pressure PID is left with the compressibility and gain errors only.

#include "nhms/control/valve_flow_inverse.h"

namespace nhms {

// k_v = A u_max / (K_v sqrt(p_S / 2)), V s/m, rounded to three significant figures: the gain casc
// was tuned with was worked out by hand that way (11.88 -> 11.9 V s/m for the nominal data), and
// the 0.2 % between them would move every trace for nothing the PID does not correct anyway.
double VelocityFeedforwardGain(const HydraulicDesign& design);

}  // namespace nhms
