#pragma once
// The pressure loop's design model, for the tests of what learns from it or runs on it (the gain
// estimator, the adaptive pressure loop): the nominal valve's spool (its bandwidth optionally
// divided) and the chamber equation at mid stroke with beta K_v and beta scaled by known factors,
//     dp_L/dt = (2 beta* / V0) (theta_q K_v* x_e sqrt((p_S - s p_L) / 2) - theta_b (A v + C_l
//     p_L)),
// x_e the opening past the overlap, integrated finely over each period with the voltage held.

#include <functional>

#include "nhms/control/valve_flow_inverse.h"

namespace nhms::test {

HydraulicDesign NominalHydraulics();
SpoolDesign NominalSpool();

class PressureDesignModel {
 public:
  // `spool_slowdown` divides the spool's bandwidth (the controller keeps the nominal one).
  PressureDesignModel(double theta_q, double theta_b, double spool_slowdown = 1);

  // u (V) held over [t, t + period), the load moving at velocity(time) (m/s).
  void Advance(double u, double t, double period, const std::function<double(double)>& velocity);
  double p_l() const { return p_l_; }  // Pa

 private:
  HydraulicDesign h_;
  SpoolDesign spool_;
  double theta_q_, theta_b_;
  double x_v_ = 0, w_ = 0, p_l_ = 0;  // spool position (share), its rate (1/s), p_L (Pa)
};

}  // namespace nhms::test
