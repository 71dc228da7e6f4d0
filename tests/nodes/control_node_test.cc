#include "nhms/nodes/control_node.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "nhms/control/controller_registry.h"
#include "nhms/core/errors.h"

namespace nhms {
namespace {

ControllerConfig Shipped() {
  return LoadControllerConfig(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
}

SensorSample AtRest(double t) {
  SensorSample s;
  s.t = t;
  s.p_a = s.p_b = 50e5;
  return s;
}

TEST(ControlNode, ReferenceAtTkComesFromTheFilterBeforeItAdvances) {
  auto node = MakeControlNode("casc-lugre", "paper", Shipped());
  BesselTrajectory expected(150.0, 0.005);
  const auto paper = MakeScenario("paper", {});
  for (int k = 0; k < 400; ++k) {
    const double t = k * 0.005;
    node->Step(AtRest(t));
    const Reference r = node->state().reference;
    const Reference e = expected.output();
    ASSERT_EQ(r.y, e.y) << "k = " << k;
    ASSERT_EQ(r.dy, e.dy) << "k = " << k;
    ASSERT_EQ(r.ddy, e.ddy) << "k = " << k;
    EXPECT_EQ(node->state().t, t);
    expected.Step(paper->RawReference(std::round(t * 1e6) * 1e-6));
  }
  EXPECT_GT(node->state().reference.y, 0.0);
  EXPECT_EQ(node->period(), 0.005);
}

TEST(ControlNode, FirstSampleAtRestAsksForNothing) {
  // Zero filter state: y_r = dy_r = ddy_r = 0 at t = 0, the plant at rest: no command.
  for (const std::string& name : ControllerNames()) {
    auto node = MakeControlNode(name, "paper", Shipped());
    const ControlOutput out = node->Step(AtRest(0.0));
    EXPECT_EQ(out.u, 0.0) << name;
    EXPECT_EQ(out.p_l_desired, 0.0) << name;
  }
}

TEST(ControlNode, ScenarioTimeIsReadToTheMicrosecond) {
  // A plant clock that accumulates 1e-4 s steps reads 3.9999999999998 at the 4 s step;
  // the node must switch the reference on the same sample as a clock that reads 4.0.
  auto exact = MakeControlNode("pi", "paper", Shipped());
  auto drifting = MakeControlNode("pi", "paper", Shipped());
  for (int k = 0; k <= 900; ++k) {
    const double t = k * 0.005;
    exact->Step(AtRest(t));
    drifting->Step(AtRest(t - 1e-12));
    ASSERT_EQ(exact->state().reference.y, drifting->state().reference.y) << "k = " << k;
  }
}

TEST(ControlNode, ResetRepeatsARunExactly) {
  auto node = MakeControlNode("casc-lugre", "paper", Shipped());
  auto run = [&] {
    std::vector<double> u;
    for (int k = 0; k < 300; ++k) {
      SensorSample s = AtRest(k * 0.005);
      s.y = 1e-3 * std::sin(k * 0.05);  // a plant that moves, to excite every update law
      s.v = 5e-2 * std::cos(k * 0.05);
      s.p_a = 50e5 + 1e5 * std::sin(k * 0.07);
      u.push_back(node->Step(s).u);
    }
    return u;
  };
  const std::vector<double> first = run();
  node->Reset();
  EXPECT_EQ(run(), first);
}

TEST(ControlNode, NonFiniteSampleIsRefused) {
  auto node = MakeControlNode("casc", "paper", Shipped());
  SensorSample s = AtRest(0.0);
  s.v = std::numeric_limits<double>::quiet_NaN();
  try {
    node->Step(s);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}

TEST(ControlNode, SetpointScenarioCanBeRetargetedThroughTheNode) {
  auto node = MakeControlNode("pi", "setpoint", Shipped());
  ASSERT_TRUE(node->setpoint_scenario()->Offer(0.002));
  for (int k = 0; k < 200; ++k) node->Step(AtRest(k * 0.005));
  EXPECT_NEAR(node->state().reference.y, 0.002, 1e-12);
}

// A control law whose output runs away after a number of updates.
class RunawayController : public Controller {
 public:
  explicit RunawayController(int finite_updates) : finite_updates_(finite_updates) {}
  const std::string& name() const override {
    static const std::string kName = "runaway";
    return kName;
  }
  void Reset() override { state_ = {}; }
  ControlOutput Update(const SensorSample& sensor, const Reference& reference) override {
    state_.t = sensor.t;
    state_.reference = reference;
    state_.rho_hat =
        updates_ < finite_updates_ ? 1.0 + updates_ : std::numeric_limits<double>::infinity();
    state_.u = updates_ < finite_updates_ ? 0.5 : std::numeric_limits<double>::quiet_NaN();
    ++updates_;
    ControlOutput out;
    out.u = state_.u;
    return out;
  }
  ControlOutput CountedUpdate(const SensorSample& sensor, const Reference& reference) override {
    return Update(sensor, reference);  // nothing here is worth counting
  }
  const ControllerState& state() const override { return state_; }

 private:
  int finite_updates_;
  int updates_ = 0;
  ControllerState state_;
};

TEST(ControlNode, ANonFiniteControllerIsAFaultNamingTheLastFiniteState) {
  ControlNode node(MakeScenario("paper", {}), std::make_unique<RunawayController>(3), 0.005, 150);
  for (int k = 0; k < 3; ++k) node.Step(AtRest(k * 0.005));
  try {
    node.Step(AtRest(0.015));
    FAIL() << "no RuntimeFault";
  } catch (const RuntimeFault& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("controller runaway went non-finite at t = 0.015 s"), std::string::npos)
        << what;
    EXPECT_NE(what.find("last finite state at t = 0.01 s"), std::string::npos) << what;
    EXPECT_NE(what.find("rho_hat = 3 kg/m^2"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_EQ(node.state().rho_hat, 3.0) << "the state stays the last finite one";
}

TEST(ControlNode, CountsTheSetpointsItsScenarioRefused) {
  auto node = MakeControlNode("pi", "setpoint", Shipped());
  EXPECT_FALSE(node->setpoint_scenario()->Offer(0.080));
  EXPECT_FALSE(node->setpoint_scenario()->Offer(1e300));
  node->Step(AtRest(0.0));
  EXPECT_EQ(node->state().setpoints_refused, 2);
  EXPECT_EQ(MakeControlNode("pi", "paper", Shipped())->setpoint_scenario(), nullptr);
}

TEST(MakeControlNode, UnknownNamesAreInputErrors) {
  EXPECT_THROW(MakeControlNode("bs3", "paper", Shipped()), InputError);
  EXPECT_THROW(MakeControlNode("pi", "sine", Shipped()), InputError);
}

}  // namespace
}  // namespace nhms

namespace nhms {
namespace {

TEST(MakeControlNode, Bs2RunsAtItsOwnPeriod) {
  ControllerConfig c = Shipped();
  c.bs2.period = 0.001;
  EXPECT_EQ(MakeControlNode("bs2", "paper", c)->period(), 0.001);
  EXPECT_EQ(MakeControlNode("casc", "paper", c)->period(), c.period);
  EXPECT_EQ(MakeControlNode("pi", "paper", c)->period(), c.period);
}

TEST(ControlNode, CountingOpsLeavesTheCommandsAsTheyWere) {
  const auto plain = MakeControlNode("casc-lugre", "paper", Shipped());
  const auto counted = MakeControlNode("casc-lugre", "paper", Shipped());
  counted->set_count_ops(true);
  SensorSample s;
  for (int k = 0; k < 100; ++k) {
    s.t = k * 0.005;
    s.y = 1e-4 * std::sin(k * 0.1);
    s.v = 1e-3 * std::cos(k * 0.1);
    s.p_a = 5e6 + 1e4 * k;
    s.p_b = 5e6;
    ASSERT_EQ(plain->Step(s).u, counted->Step(s).u) << "k = " << k;
  }
  const OpsPerUpdate ops = counted->ops_per_update();
  EXPECT_GT(ops.mul_div, 10);
  EXPECT_GT(ops.add_sub, 10);
  EXPECT_GT(ops.functions, 2);
  EXPECT_EQ(plain->ops_per_update().mul_div, 0);  // nothing counted when off
}

}  // namespace
}  // namespace nhms
