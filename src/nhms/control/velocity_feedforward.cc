#include "nhms/control/velocity_feedforward.h"

#include <cmath>

namespace nhms {
namespace {

// x to `digits` significant figures, by an exact power of ten (10^k is exact for the k here), so
// that e.g. 11.88 to three gives the double nearest 11.9, as the literal 11.9 is.
double RoundToSignificantFigures(double x, int digits) {
  if (x == 0 || !std::isfinite(x)) return x;
  const int decimals = digits - 1 - static_cast<int>(std::floor(std::log10(std::fabs(x))));
  const double scale = std::pow(10.0, std::abs(decimals));
  return decimals >= 0 ? std::round(x * scale) / scale : std::round(x / scale) * scale;
}

}  // namespace

double VelocityFeedforwardGain(const HydraulicDesign& design) {
  // The valve's inverse at v = 1 m/s, dp_L/dt = 0, p_L = 0: A / (flow per volt at p_S / 2).
  const double exact = ValveFlowInverse(design).Voltage(1.0, 0.0, 0.0);
  return RoundToSignificantFigures(exact, 3);
}

}  // namespace nhms
