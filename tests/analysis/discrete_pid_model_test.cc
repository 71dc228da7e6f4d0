#include "nhms/analysis/discrete_pid_model.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/control/pressure_pid.h"

namespace nhms::test {
namespace {

constexpr double kT = 0.005;

PressurePidGains Gains() {
  PressurePidGains g;
  g.kp = 1.35e-6;
  g.ki = 1e-4;
  g.kd = 5e-9;
  g.derivative_filter = 0.0025;
  g.u_max = 10;
  return g;
}

TEST(DiscretePidModel, RunsAsPressurePidDoes) {
  // Away from the clamp and with v = 0 the model is the implementation: the same voltages from
  // the same errors, the first sample included (no derivative kick: the model starts at rest).
  PressurePid pid(Gains(), kT);
  const DiscretePidModel model = DiscretePidModel::Of(Gains(), kT);
  std::mt19937 random(7);
  std::normal_distribution<double> error_pa(0, 2e4);
  std::vector<double> errors(200);
  for (double& e : errors) e = error_pa(random);
  // The implementation's last error starts as the first error: no kick.
  Eigen::Vector3d x(0, 0, errors[0]);
  for (std::size_t k = 0; k < errors.size(); ++k) {
    const double expected = pid.Update(errors[k], 0, 0);
    const double modelled = (model.c * x)(0) + model.d * errors[k];
    x = model.a * x + model.b * errors[k];
    ASSERT_NEAR(modelled, expected, 1e-12 * (1 + std::abs(expected))) << "sample " << k;
  }
}

TEST(DiscretePidModel, ResponseIsTheZTransformOfTheLaw) {
  // C(z) = K_P + K_I T z / (z - 1) + K_D (z - 1) / ((tau + T) z - tau).
  const PressurePidGains g = Gains();
  const DiscretePidModel model = DiscretePidModel::Of(g, kT, 1.7);
  for (double w : {3.0, 60.0, 400.0}) {
    const std::complex<double> z = std::polar(1.0, w * kT);
    const std::complex<double> law =
        1.7 * (g.kp + g.ki * kT * z / (z - 1.0) +
               g.kd * (z - 1.0) / ((g.derivative_filter + kT) * z - g.derivative_filter));
    EXPECT_NEAR(std::abs(model.Response(w, kT) - law), 0, 1e-12 * std::abs(law)) << w;
  }
}

}  // namespace
}  // namespace nhms::test
