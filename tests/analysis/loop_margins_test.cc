#include "nhms/analysis/loop_margins.h"

#include <cmath>

#include <gtest/gtest.h>

namespace nhms::test {
namespace {

TEST(LoopMargins, SampledIntegratorHasItsClosedFormMargins) {
  // L(z) = k T / (z - 1): |L| = k T / (2 sin(w T / 2)), arg L = -90 deg - w T / 2, so the gain
  // crossover is at 2 sin(w_c T / 2) = k T with PM = 90 deg - w_c T / 2, and the phase reaches
  // -180 deg at the Nyquist frequency, where L = -k T / 2: GM = 2 / (k T).
  const double T = 0.005, k = 120;
  const auto open_loop = [&](double w) { return k * T / (std::polar(1.0, w * T) - 1.0); };
  const LoopMargins m = MarginsOf(open_loop, 1, M_PI / T);
  const double w_c = 2 / T * std::asin(k * T / 2);
  EXPECT_NEAR(m.gain_crossover, w_c, 1e-9 * w_c);
  EXPECT_NEAR(m.phase_margin_deg, 90 - w_c * T / 2 * 180 / M_PI, 1e-7);
  EXPECT_NEAR(m.phase_crossover, M_PI / T, 1e-9);
  EXPECT_NEAR(m.gain_margin, 2 / (k * T), 1e-9);
}

TEST(LoopMargins, DelayedIntegratorPastItsMarginsIsUnstable) {
  // A continuous K / s behind a delay of 3 samples: arg = -90 deg - 3 w T. With K large enough
  // the phase passes -180 deg below the gain crossover: PM < 0 and GM < 1.
  const double T = 0.005;
  for (const double gain : {40.0, 150.0}) {
    const auto open_loop = [&](double w) {
      return gain / std::complex<double>(0, w) * std::polar(1.0, -3 * w * T);
    };
    const LoopMargins m = MarginsOf(open_loop, 1, M_PI / T);
    const double w_180 = M_PI / 2 / (3 * T);
    EXPECT_NEAR(m.gain_crossover, gain, 1e-6 * gain);
    EXPECT_NEAR(m.phase_margin_deg, 90 - 3 * gain * T * 180 / M_PI, 1e-6);
    EXPECT_NEAR(m.phase_crossover, w_180, 1e-6 * w_180);
    EXPECT_NEAR(m.gain_margin, w_180 / gain, 1e-6);
    EXPECT_EQ(m.phase_margin_deg > 0, m.gain_margin > 1);
  }
}

}  // namespace
}  // namespace nhms::test
