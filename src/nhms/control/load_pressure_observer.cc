#include "nhms/control/load_pressure_observer.h"

#include <cmath>

namespace nhms {

LoadPressureObserver::LoadPressureObserver(double rate_per_s, double period_s) {
  if (rate_per_s > 0) {
    const double z = std::exp(-rate_per_s * period_s);
    gain_pressure_ = 1 - z * z;
    gain_rise_ = (1 - z) * (1 - z);
  } else {
    gain_pressure_ = 1;
    gain_rise_ = 0;
  }
}

void LoadPressureObserver::Reset() {
  estimate_ = missed_rise_ = 0;
  first_ = true;
}

template <typename S>
S LoadPressureObserver::Update(const S& p_l_measured, const S& predicted_rise) {
  if (first_) {
    first_ = false;
    estimate_ = ValueOf(p_l_measured);
    return p_l_measured;
  }
  const S predicted = S(estimate_) + predicted_rise + missed_rise_;
  const S innovation = p_l_measured - predicted;
  const S estimate = predicted + gain_pressure_ * innovation;
  estimate_ = ValueOf(estimate);
  missed_rise_ = ValueOf(S(missed_rise_) + gain_rise_ * innovation);
  return estimate;
}

template double LoadPressureObserver::Update(const double&, const double&);
template CountingScalar LoadPressureObserver::Update(const CountingScalar&, const CountingScalar&);

}  // namespace nhms
