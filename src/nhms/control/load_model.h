#pragma once
// The load and friction model a controller is designed with (docs/model.md symbols, SI). The plant
// keeps the true values; a controller sees nominal values scaled by model-error factors.

namespace nhms {

struct LoadModel {
  double mass = 0;        // M, kg
  double area = 0;        // A, m^2
  double stiffness = 0;   // k, N/m
  double damping = 0;     // d, N s/m
  double sigma0 = 0;      // LuGre bristle stiffness, N/m
  double sigma1 = 0;      // LuGre bristle damping, N s/m
  double sigma2 = 0;      // viscous friction, N s/m
  double f_coulomb = 0;   // F_c, N
  double f_static = 0;    // F_s, N
  double v_stribeck = 0;  // v_s, m/s
};

// Multiplies each uncertain parameter of a model (seed section 4: M* = 0.9 M, ...).
// F_c, F_s and v_s are taken as known.
struct ModelErrorFactors {
  double mass = 1, area = 1, stiffness = 1, damping = 1, sigma0 = 1, sigma1 = 1, sigma2 = 1;

  LoadModel Apply(const LoadModel& nominal) const {
    LoadModel m = nominal;
    m.mass *= mass;
    m.area *= area;
    m.stiffness *= stiffness;
    m.damping *= damping;
    m.sigma0 *= sigma0;
    m.sigma1 *= sigma1;
    m.sigma2 *= sigma2;
    return m;
  }
};

}  // namespace nhms
