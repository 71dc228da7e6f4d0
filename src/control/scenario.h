#pragma once
// Raw reference r(t) before trajectory initialisation.

#include <memory>
#include <string>

namespace nhms {

class Scenario {
 public:
  virtual ~Scenario() = default;
  virtual const std::string& name() const = 0;
  virtual double RawReference(double t) const = 0;  // m
  virtual double duration() const = 0;              // s; 0 = open-ended
};

// "paper" (CONTROL.md table, 12 s) or "setpoint" (a SetpointScenario starting at 0 m).
// Throws InputError naming the scenario otherwise.
std::unique_ptr<Scenario> MakeScenario(const std::string& name);

// Holds a target position that can be changed while running (NHMS_SETPOINT).
class SetpointScenario : public Scenario {
 public:
  explicit SetpointScenario(double target_m = 0.0);
  const std::string& name() const override;
  double RawReference(double t) const override;
  double duration() const override { return 0.0; }
  void SetTarget(double target_m);  // throws InputError if not finite
 private:
  double target_;
};

}  // namespace nhms
