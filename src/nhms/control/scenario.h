#pragma once
// Raw reference r(t) before trajectory initialisation.

#include <memory>
#include <string>
#include <vector>

#include "nhms/control/figures_of_merit.h"

namespace nhms {

class Scenario {
 public:
  virtual ~Scenario() = default;
  virtual const std::string& name() const = 0;
  virtual double RawReference(double t) const = 0;  // m
  virtual double duration() const = 0;              // s; 0 = open-ended
  // Its own windows of the figures of merit (paper: the seed's Table 2); none: a run takes one
  // window over its whole span. A run takes those it covers (DefaultWindows).
  virtual std::vector<TimeWindow> own_windows() const { return {}; }
};

// What scenarios are built with: the control period (a CSV scenario's last row must come at
// least one period after the one before) and the largest |target| a setpoint, or a CSV
// scenario's r, may have.
// The config's, as ScenarioLimitsOf (control/control_node.h) reads them.
struct ScenarioLimits {
  double period_s = 0;          // s
  double setpoint_limit_m = 0;  // m
};

// The built-in scenarios' names, as on every command line.
inline constexpr char kPaperScenario[] = "paper";
inline constexpr char kSetpointScenario[] = "setpoint";

// kPaperScenario (docs/control.md table, 12 s), kSetpointScenario (a SetpointScenario starting at
// 0 m), or a file whose name ends in ".csv" (CsvScenario). Throws InputError naming the scenario
// otherwise.
std::unique_ptr<Scenario> MakeScenario(const std::string& name, const ScenarioLimits& limits);

// Whether `name` names a scenario file rather than a built-in scenario.
bool IsScenarioFile(const std::string& name);

// Holds a target position that can be changed while running (NHMS_SETPOINT). Targets beyond
// +-limit and non-finite ones are refused and counted; the last accepted one holds.
class SetpointScenario : public Scenario {
 public:
  explicit SetpointScenario(double limit_m);
  const std::string& name() const override;
  double RawReference(double t) const override;
  double duration() const override { return 0.0; }
  bool Offer(double target_m);  // false: refused (and counted)
  // Why Offer would refuse the target: "not finite", "beyond the stroke less its margin"; ""
  // when it would take it.
  std::string Refusal(double target_m) const;
  long refused() const { return refused_; }
  double limit() const { return limit_; }  // m, the largest |target| taken

 private:
  double limit_;  // m
  double target_ = 0.0;
  long refused_ = 0;
};

}  // namespace nhms
