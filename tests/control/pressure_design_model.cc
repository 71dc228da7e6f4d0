#include "control/pressure_design_model.h"

#include <algorithm>
#include <cmath>

namespace nhms::test {

HydraulicDesign NominalHydraulics() {
  HydraulicDesign h;
  h.area = 946e-6;
  h.volume = 1.2e-3;
  h.bulk_modulus = 7e8;
  h.leakage = 2e-12;
  h.flow_gain = 3.56e-7;
  h.supply_pressure = 100e5;
  h.u_max = 10;
  h.overlap = 0.02;
  return h;
}

SpoolDesign NominalSpool() { return {502.655, 0.7}; }

PressureDesignModel::PressureDesignModel(double theta_q, double theta_b, double spool_slowdown)
    : h_(NominalHydraulics()),
      spool_{NominalSpool().omega / spool_slowdown, NominalSpool().zeta},
      theta_q_(theta_q),
      theta_b_(theta_b) {}

void PressureDesignModel::Advance(double u, double t, double period,
                                  const std::function<double(double)>& velocity) {
  const HydraulicDesign& h = h_;
  const double stiffness = 2 * h.bulk_modulus / h.volume;
  const int substeps = 200;
  const double dt = period / substeps;
  const auto rates = [&](double xv, double wv, double pl, double time, double out[3]) {
    out[0] = wv;
    out[1] = spool_.omega * spool_.omega * (u / h.u_max - xv) - 2 * spool_.zeta * spool_.omega * wv;
    const double xe = xv > h.overlap ? xv - h.overlap : (xv < -h.overlap ? xv + h.overlap : 0);
    const double drop = xe >= 0 ? h.supply_pressure - pl : h.supply_pressure + pl;
    out[2] = stiffness * (theta_q_ * h.flow_gain * xe * std::sqrt(std::max(drop, 0.0) / 2) -
                          theta_b_ * (h.area * velocity(time) + h.leakage * pl));
  };
  for (int i = 0; i < substeps; ++i) {
    const double s = t + i * dt;
    // Explicit midpoint.
    double k1[3], k2[3];
    rates(x_v_, w_, p_l_, s, k1);
    rates(x_v_ + 0.5 * dt * k1[0], w_ + 0.5 * dt * k1[1], p_l_ + 0.5 * dt * k1[2], s + 0.5 * dt,
          k2);
    x_v_ += dt * k2[0];
    w_ += dt * k2[1];
    p_l_ += dt * k2[2];
  }
}

}  // namespace nhms::test
