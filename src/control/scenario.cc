#include "control/scenario.h"

#include <cmath>

#include "core/errors.h"

namespace nhms {
namespace {

// CONTROL.md "Reference": a 5 Hz sine, steps between -1 and 10 mm, then a low-load phase near 0.
class PaperScenario : public Scenario {
 public:
  const std::string& name() const override {
    static const std::string kName = "paper";
    return kName;
  }

  double RawReference(double t) const override {
    constexpr double kMm = 1e-3;
    constexpr double kPi = 3.14159265358979323846;
    if (t < 0.0) return 0.0;
    if (t < 3.0) return 4.5 * kMm + 5.5 * kMm * std::sin(2.0 * kPi * 5.0 * t);
    if (t < 9.0) return (static_cast<int>(std::floor(t - 3.0)) % 2 == 0) ? 10.0 * kMm : -1.0 * kMm;
    if (t >= 10.0 && t < 11.0) return 1.0 * kMm;
    return 0.0;
  }

  double duration() const override { return 12.0; }
};

}  // namespace

std::unique_ptr<Scenario> MakeScenario(const std::string& name) {
  if (name == "paper") return std::make_unique<PaperScenario>();
  if (name == "setpoint") return std::make_unique<SetpointScenario>();
  throw InputError("unknown scenario '" + name + "' (valid: paper, setpoint)");
}

SetpointScenario::SetpointScenario(double target_m) : target_(0.0) { SetTarget(target_m); }

const std::string& SetpointScenario::name() const {
  static const std::string kName = "setpoint";
  return kName;
}

double SetpointScenario::RawReference(double) const { return target_; }

void SetpointScenario::SetTarget(double target_m) {
  if (!std::isfinite(target_m)) {
    throw InputError("setpoint: target position must be finite (got " + std::to_string(target_m) +
                     ")");
  }
  target_ = target_m;
}

}  // namespace nhms
