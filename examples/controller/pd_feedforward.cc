// A position controller that is not part of nhms: PD on the position error with the velocity
// feed-forward of the valve's nominal flow gain, u = k_v dy_r + K_P (y_r - y) + K_D (dy_r - v).
// It is registered with the library as "pd-ff" and run on the paper scenario in process, through
// the same nodes and figures of merit as nhms-run; the JSON it prints is nhms-run --json's.
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>

#include "nhms/control/controller.h"
#include "nhms/control/controller_registry.h"
#include "nhms/control/op_count.h"
#include "nhms/control/scenario.h"
#include "nhms/core/program.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/figures/run_summary.h"
#include "nhms/nodes/control_node.h"
#include "nhms/plant/plant.h"

namespace {

class PdFeedforward : public nhms::Controller {
 public:
  // k_v (V s/m) as the config derives it for casc (velocity_feedforward.h), u_max its valve's.
  PdFeedforward(double velocity_feedforward, double u_max)
      : velocity_feedforward_(velocity_feedforward), u_max_(u_max) {}

  const std::string& name() const override { return name_; }
  void Reset() override { state_ = nhms::ControllerState{}; }
  nhms::ControlOutput Update(const nhms::SensorSample& sensor,
                             const nhms::Reference& reference) override {
    return UpdateOn<double>(sensor, reference);
  }
  // The same arithmetic on the counting scalar, for nhms-run --count-ops.
  nhms::ControlOutput CountedUpdate(const nhms::SensorSample& sensor,
                                    const nhms::Reference& reference) override {
    return UpdateOn<nhms::CountingScalar>(sensor, reference);
  }
  const nhms::ControllerState& state() const override { return state_; }

 private:
  static constexpr double kP = 300;  // V/m
  static constexpr double kD = 2;    // V s/m

  template <typename S>
  nhms::ControlOutput UpdateOn(const nhms::SensorSample& sensor, const nhms::Reference& reference) {
    const S e = S(reference.y) - S(sensor.y);
    const S de = S(reference.dy) - S(sensor.v);
    const S u = velocity_feedforward_ * S(reference.dy) + kP * e + kD * de;
    state_.t = sensor.t;
    state_.reference = reference;
    state_.z1 = nhms::ValueOf(-e);
    state_.u = std::clamp(nhms::ValueOf(u), -u_max_, u_max_);
    return {state_.u, 0.0};
  }

  const std::string name_ = "pd-ff";
  double velocity_feedforward_;  // V s/m
  double u_max_;                 // V
  nhms::ControllerState state_;
};

}  // namespace

int main(int argc, char** argv) {
  return nhms::RunProgram("pd_feedforward", [&] {
    // Drives the valve itself (no desired pressure) and reads no section of its own.
    nhms::RegisterController({"pd-ff",
                              "",
                              false,
                              [](const nhms::ControllerConfig& config) {
                                return std::make_unique<PdFeedforward>(
                                    config.pressure_pid.velocity_feedforward,
                                    config.hydraulics.u_max);
                              },
                              {}});
    const std::string model = argc > 1 ? argv[1] : NHMS_MODEL;
    const nhms::ControllerConfig config =
        nhms::LoadControllerConfig(argc > 2 ? argv[2] : NHMS_CONFIG);
    const auto plant = nhms::Plant::FromFile(model);
    const auto node = nhms::MakeControlNode("pd-ff", "paper", config);
    const auto scenario = nhms::MakeScenario("paper", nhms::ScenarioLimitsOf(config));
    nhms::ClosedLoopOptions loop;
    loop.duration_s = scenario->duration();
    const nhms::RunTrace trace = nhms::RunClosedLoop(*plant, *node, loop);
    const nhms::RunSummary summary =
        nhms::Summarize(trace, plant->parameters().u_max,
                        nhms::DefaultWindows(scenario->own_windows(), {0.0, loop.duration_s}));
    std::cout << nhms::ToJson("paper", {summary}).dump() << "\n";
    return 0;
  });
}
