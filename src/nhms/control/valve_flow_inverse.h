#pragma once
// casc-ff's feed-forward voltage (docs/control.md "casc-ff"): the valve's flow characteristic
// inverted on the controller's nominal hydraulic model. The flow the load needs for the chambers
// to follow dp_Ld/dt is Q = A v + (V0 / 2 beta) dp_Ld/dt + C_l p_L (symmetric chambers at mid
// stroke, docs/model.md "Chambers"); a critically centred valve passes K_v x sqrt((p_S - s p_L)/2)
// per unit opening x = u / u_max, s the sign of the flow, so u = Q / (flow per volt at p_L).

namespace nhms {

// The controller's nominal hydraulic data (config nominal_hydraulics, area from nominal_plant),
// not the plant's.
struct HydraulicDesign {
  double area = 0;             // A, m^2
  double volume = 0;           // V0, each chamber at mid stroke, m^3
  double bulk_modulus = 0;     // beta, Pa
  double leakage = 0;          // C_l, m^3/(s Pa)
  double flow_gain = 0;        // K_v, m^3/(s sqrt(Pa)) at full opening
  double supply_pressure = 0;  // p_S, Pa
  double u_max = 0;            // V, the voltage of full opening
  double overlap = 0;          // x_ov, share of the spool stroke the lands overlap the ports
};

// The spool as the controller designer knows it (config nominal_hydraulics): bs2 propagates it,
// casc's gain estimator drives its regressor through it.
struct SpoolDesign {
  double omega = 0;  // w_sp, rad/s
  double zeta = 0;   // zeta_sp
};

class ValveFlowInverse {
 public:
  explicit ValveFlowInverse(const HydraulicDesign& design);

  // The voltage whose steady flow is what v (m/s), dp_L/dt (Pa/s) and p_L (Pa) need. Not
  // clamped: the PID adds to it and clamps the sum. On double or CountingScalar.
  template <typename S>
  S Voltage(const S& velocity, const S& p_l_rate, const S& p_l) const;

 private:
  HydraulicDesign design_;
  double compliance_;      // V0 / (2 beta), m^3/Pa
  double volts_per_flow_;  // u_max sqrt(2) / K_v, V sqrt(Pa) s/m^3
  double min_drop_;        // Pa, the smallest p_S - s p_L the inverse divides by
};

}  // namespace nhms
