#include "nhms/control/scenario.h"

#include <cmath>

#include "nhms/control/csv_scenario.h"
#include "nhms/core/errors.h"

namespace nhms {
namespace {

// docs/control.md "Scenarios": a 5 Hz sine, steps between -1 and 10 mm, then a low-load phase near
// 0.
class PaperScenario : public Scenario {
 public:
  const std::string& name() const override {
    static const std::string kName = kPaperScenario;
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
  std::vector<TimeWindow> own_windows() const override { return PaperWindows(); }
};

}  // namespace

bool IsScenarioFile(const std::string& name) {
  constexpr char kSuffix[] = ".csv";
  constexpr std::size_t kLength = sizeof kSuffix - 1;
  return name.size() > kLength && name.compare(name.size() - kLength, kLength, kSuffix) == 0;
}

std::unique_ptr<Scenario> MakeScenario(const std::string& name, const ScenarioLimits& limits) {
  if (name == kPaperScenario) return std::make_unique<PaperScenario>();
  if (name == kSetpointScenario) return std::make_unique<SetpointScenario>(limits.setpoint_limit_m);
  if (IsScenarioFile(name))
    return std::make_unique<CsvScenario>(name, limits.period_s, limits.setpoint_limit_m);
  throw InputError("unknown scenario '" + name + "' (valid: " + kPaperScenario + ", " +
                   kSetpointScenario + ", FILE.csv)");
}

SetpointScenario::SetpointScenario(double limit_m) : limit_(limit_m) {}

const std::string& SetpointScenario::name() const {
  static const std::string kName = kSetpointScenario;
  return kName;
}

double SetpointScenario::RawReference(double) const { return target_; }

bool SetpointScenario::Offer(double target_m) {
  if (!Refusal(target_m).empty()) {
    ++refused_;
    return false;
  }
  target_ = target_m;
  return true;
}

std::string SetpointScenario::Refusal(double target_m) const {
  if (!std::isfinite(target_m)) return "not finite";
  if (!(std::fabs(target_m) <= limit_)) return "beyond the stroke less its margin";
  return "";
}

}  // namespace nhms
