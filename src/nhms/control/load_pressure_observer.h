#pragma once
// The load pressure from the chamber model and the sensor (docs/control.md "Quiet at rest"). At
// rest the pressure sensor's noise is what moves the load: a held load sits where the spool
// feeds the leakage at its overlap's edge, and there one period's command noise moves p_L by
// several kPa, each kPa some 13 um of load. The chamber model knows how p_L rose over the period
// just ended (the gain estimator's regression, PressureLoopGainEstimator::predicted_rise); the
// observer follows it and corrects with the sensor through a second state, a rise the model
// misses (leakage, a valve that is not the nominal one), so that it carries no offset:
//
//     p- = p + rise + b,   nu = p_L - p-,   p = p- + g_p nu,   b = b + g_b nu,
//
// both poles of the error at exp(-rate T): g_p = 1 - z^2, g_b = (1 - z)^2, z = exp(-rate T).

#include "nhms/control/op_count.h"

namespace nhms {

class LoadPressureObserver {
 public:
  // rate: 1/s, how fast the estimate's error decays; 0: the estimate is the sensor.
  LoadPressureObserver(double rate_per_s, double period_s);

  void Reset();
  // At t_k: the measured p_L (Pa) and the model's rise of p_L over the period just ended (Pa).
  // Returns the estimate (Pa).
  template <typename S>
  S Update(const S& p_l_measured, const S& predicted_rise);
  double estimate() const { return estimate_; }  // Pa
  // From the sensor's p_L (Pa), the missed rise as learnt.
  void Restart(double p_l_measured) { estimate_ = p_l_measured; }

 private:
  double gain_pressure_;    // g_p
  double gain_rise_;        // g_b
  double estimate_ = 0;     // Pa
  double missed_rise_ = 0;  // Pa per period, b
  bool first_ = true;
};

}  // namespace nhms
