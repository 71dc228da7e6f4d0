#pragma once
// Where the pressure loop is linearised: the load held at position y and velocity v, the load
// pressure p_L, and the spool and mean chamber pressure that keep the chambers steady there.

#include <string>

#include "nhms/plant/plant_parameters.h"

namespace nhms {

struct PressureOperatingPoint {
  std::string name;
  double y = 0, v = 0;      // load, held: m, m/s
  double p_l = 0;           // Pa
  double x_v = 0;           // spool, normalised; steady, so the voltage is x_v u_max
  double p_a = 0, p_b = 0;  // Pa, p_a - p_b = p_l
  bool steady = false;      // chambers at rest (false only at the overlap edge, below)
};

// Solves Q_A = A v + C_l p_L and Q_B = -(A v + C_l p_L) for the spool and the mean pressure, with
// the plant's own flow functions (HydraulicEquations). Where that flow is 0 the spool may sit
// anywhere in its overlap, where the valve has no gain: the point is then taken at the overlap's
// edge, `edge_opening` beyond it, with the chambers at p_S / 2 +- p_L / 2 (not quite steady: the
// lands just open). RuntimeFault if the valve cannot pass that flow at p_L.
PressureOperatingPoint TrimPressureLoop(const PlantParameters& plant, const std::string& name,
                                        double y, double v, double p_l, double edge_opening = 1e-4);

}  // namespace nhms
