// The controller end over memq:// (nodes/control_responder.h): its cache, reset, finish and
// setpoints, and the sims it refuses (paired with another, another rate, inner loop or model).
#include "nhms/nodes/control_responder.h"

#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/nodes/lockstep_sim.h"
#include "nhms/nodes/sim_node.h"

#include "nodes/loop_over_memq.h"

namespace nhms {
namespace {

using namespace std::chrono_literals;

// The controller end: a sim that obeys another controller is never answered. A newcomer is
// refused (InputError); a partner the sim let go is told so (RuntimeFault). Another sim's
// sensor messages are counted, not answered, and its final status does not end the run.
TEST_F(LoopOverMemq, AControllerNeverAnswersASimPairedWithAnother) {
  std::int64_t commands = 0;
  const Subscription<command_t> command_count(transport_, channels_.command,
                                              [&](const command_t&) { ++commands; });
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponder responder(transport_, channels_, *node, "pi");
  const auto send = [&](std::int64_t seq, std::int64_t sim, std::int64_t partner) {
    SensorSample sample;
    sample.t = seq * 0.005;
    sensor_t s = ToSensorMessage(sample, seq);
    s.sim_session = sim;
    s.controller_session = partner;
    transport_.Publish(channels_.sensor, s);
    transport_.Drain();
  };
  try {
    send(0, kGateSim, kCtrlB);
    FAIL() << "a sim paired with another controller";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("TEST_SENSOR: the sim there (pid 0, session "
                                          "0000000000001111) obeys another controller (pid 0, "
                                          "session 000000000000bbbb): refusing to be a second "
                                          "controller",
                                          0),
              0u)
        << e.what();
  }
  EXPECT_EQ(commands, 0);

  send(0, kGateSim, 0);  // unpaired: answered
  send(1, kGateSim, responder.session());
  EXPECT_EQ(commands, 2);
  EXPECT_EQ(responder.served_sim(), kGateSim);
  send(2, 0x2222, 0);  // another sim, while the served one is alive
  EXPECT_EQ(commands, 2);
  EXPECT_EQ(responder.stats().sensors_other_sim, 1);
  sim_status_t other_final{};
  other_final.sim_session = 0x2222;
  other_final.finished = true;
  transport_.Publish(channels_.sim_status, other_final);
  transport_.Drain();
  EXPECT_FALSE(responder.finished()) << "another sim's final status";
  EXPECT_THROW(send(2, kGateSim, kCtrlB), RuntimeFault) << "the sim let it go and took another";
  EXPECT_EQ(commands, 2);
}

class ResponderOverMemq : public LoopOverMemq {
 protected:
  ResponderOverMemq()
      : commands_(transport_, channels_.command,
                  [this](const command_t& c) { command_log_.push_back(c); }) {}

  sensor_t Sensor(std::int64_t seq, double y = 0) {
    SensorSample s;
    s.t = seq * 0.005;
    s.y = y;
    s.p_a = s.p_b = 50e5;
    return ToSensorMessage(s, seq);
  }
  void Send(const sensor_t& sensor) {
    transport_.Publish(channels_.sensor, sensor);
    transport_.Drain();
  }

  Subscription<command_t> commands_;
  std::vector<command_t> command_log_;
};

TEST_F(ResponderOverMemq, ARepeatedSeqGetsTheCachedAnswerWithoutASecondStep) {
  const auto node = MakeControlNode("casc-lugre", "paper", Config());
  const auto reference = MakeControlNode("casc-lugre", "paper", Config());
  ControlResponder responder(transport_, channels_, *node, "casc-lugre");
  for (std::int64_t k = 0; k < 900; ++k) {
    const sensor_t s = Sensor(k, 1e-6 * k);
    Send(s);
    if (k % 3 == 0) Send(s);  // the sim repeated it
    const ControlOutput expected = reference->Step(ToSensorSample(s));
    ASSERT_EQ(command_log_.back().seq, k);
    ASSERT_EQ(command_log_.back().utime, s.utime);
    ASSERT_EQ(command_log_.back().u, expected.u) << "k = " << k;
    ASSERT_EQ(command_log_.back().p_l_desired, expected.p_l_desired) << "k = " << k;
  }
  EXPECT_EQ(command_log_.back().controller, "casc-lugre");
  EXPECT_EQ(responder.stats().answered, 900);
  EXPECT_EQ(responder.stats().repeats_answered, 300);
  EXPECT_EQ(command_log_.size(), 1200u);
}

TEST_F(ResponderOverMemq, ANewSimSessionIsANewRunAndOldReplayedOrBadSensorsAreIgnored) {
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponderOptions options;
  options.takeover_after = std::chrono::milliseconds(1);
  ControlResponder responder(transport_, channels_, *node, "pi", options);
  for (std::int64_t k = 0; k < 1000; ++k) Send(Sensor(k));
  const command_t first_run_late = command_log_.back();
  Send(Sensor(500));  // older than the last answered: ignored
  Send(Sensor(0));    // seq 0 replayed within the run: ignored, no reset
  sensor_t broken = Sensor(1000);
  broken.y = kNaN;
  Send(broken);  // not finite: ignored
  EXPECT_EQ(command_log_.size(), 1000u);
  EXPECT_EQ(responder.stats().sensors_old, 2);
  EXPECT_EQ(responder.stats().sensors_refused, 1);
  EXPECT_EQ(responder.stats().runs, 1);

  std::this_thread::sleep_for(std::chrono::milliseconds(2));  // the first sim fell silent
  for (std::int64_t k = 0; k < 1000; ++k) {                   // a sim started over: a new session
    sensor_t s = Sensor(k);
    s.sim_session = 0x5e55;
    Send(s);
  }
  EXPECT_EQ(responder.stats().runs, 2);
  EXPECT_EQ(command_log_.back().u, first_run_late.u);  // the node was reset: the same answers
  EXPECT_FALSE(responder.finished());
}

TEST_F(ResponderOverMemq, FinishesOnTheSimsFinalStatusOrPastItsDuration) {
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponder responder(transport_, channels_, *node, "pi", {/*duration_s=*/0.1});
  sim_status_t status{};
  status.finished = true;
  status.control_period = 0.005;  // the controller's: a status that disagrees is refused
  transport_.Publish(channels_.sim_status, status);
  transport_.Drain();
  EXPECT_FALSE(responder.finished()) << "a final status before any answer is another run's";
  for (std::int64_t k = 0; k < 20; ++k) Send(Sensor(k));
  EXPECT_FALSE(responder.finished());
  Send(Sensor(20));  // t = 0.1 s: past the duration, not answered
  EXPECT_EQ(responder.stats().answered, 20);
  EXPECT_TRUE(responder.finished());

  const auto other = MakeControlNode("pi", "paper", Config());
  ControlResponder served(transport_, channels_, *other, "pi");
  Send(Sensor(0));
  transport_.Publish(channels_.sim_status, status);
  transport_.Drain();
  EXPECT_TRUE(served.finished());
}

TEST_F(ResponderOverMemq, FollowsFiniteSetpointsAndRefusesTheRest) {
  const auto node = MakeControlNode("casc-lugre", "setpoint", Config());
  ControlResponderOptions options;
  options.follow_setpoints = true;
  ControlResponder responder(transport_, channels_, *node, "casc-lugre", options);
  std::vector<setpoint_answer_t> answers;
  Subscription<setpoint_answer_t> answer_log(
      transport_, channels_.setpoint_answer,
      [&](const setpoint_answer_t& m) { answers.push_back(m); });
  setpoint_t setpoint{};
  setpoint.utime = 11;
  setpoint.position = 0.005;
  transport_.Publish(channels_.setpoint, setpoint);
  setpoint.utime = 12;
  setpoint.position = kNaN;
  transport_.Publish(channels_.setpoint, setpoint);
  setpoint.utime = 13;
  setpoint.position = kInf;
  transport_.Publish(channels_.setpoint, setpoint);
  const std::uint8_t garbage[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  transport_.PublishBytes(channels_.setpoint, garbage, sizeof garbage);
  transport_.Drain();
  EXPECT_EQ(responder.stats().setpoints_taken, 1);
  EXPECT_EQ(responder.stats().setpoints_non_finite, 2);
  EXPECT_EQ(responder.stats().setpoints_beyond_stroke, 0);
  EXPECT_EQ(responder.setpoints_undecodable(), 1);
  // Each decoded one answered at once, before any sensor message, echoing its utime.
  ASSERT_EQ(answers.size(), 3u);
  EXPECT_EQ(answers[0].utime, 11);
  EXPECT_TRUE(answers[0].taken);
  EXPECT_EQ(answers[0].refusal, "");
  EXPECT_EQ(answers[0].answered_by, "nhms-ctrl casc-lugre");
  for (int i : {1, 2}) {
    EXPECT_EQ(answers[i].utime, 12 + i - 1);
    EXPECT_FALSE(answers[i].taken);
    EXPECT_EQ(answers[i].refusal, "not finite");
  }
  EXPECT_NEAR(answers[2].limit, Config().setpoint.limit(), 1e-15);
  EXPECT_EQ(node->scenario().RawReference(0), 0.005);  // the finite one, and it held

  // The filtered reference heads for it.
  for (std::int64_t k = 0; k < 200; ++k) Send(Sensor(k));
  EXPECT_NEAR(node->state().reference.y, 0.005, 1e-5);
}

// docs/control.md "Setpoints": beyond the stroke less its margin (here 48 mm) is refused like a
// non-finite target, counted in the controller state, and the load stays at the last valid one.
TEST_F(LoopOverMemq, SetpointsBeyondTheStrokeAreRefusedCountedAndTheLoadHolds) {
  TraceListener listener(transport_, channels_);
  std::vector<controller_state_t> states;
  Subscription<controller_state_t> state_log(
      transport_, channels_.controller_state,
      [&](const controller_state_t& m) { states.push_back(m); });
  const auto node = MakeControlNode("casc-lugre", "setpoint", Config());
  ControlResponderOptions options;
  options.follow_setpoints = true;
  ControlResponder responder(transport_, channels_, *node, "casc-lugre", options);
  setpoint_t setpoint{};
  for (const double target : {0.005, 0.080, 1e300}) {
    setpoint.position = target;
    transport_.Publish(channels_.setpoint, setpoint);
  }
  transport_.Drain();
  EXPECT_EQ(responder.stats().setpoints_taken, 1);
  EXPECT_EQ(responder.stats().setpoints_beyond_stroke, 2);

  SimOptions sim_options;
  sim_options.period_s = Config().period;
  sim_options.duration_s = 2.0;
  SimNode sim(*plant_, transport_, channels_, "lockstep", sim_options);
  EXPECT_EQ(RunLockstep(sim, {}), 400);
  transport_.Drain();

  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.back().setpoints_refused, 2);
  EXPECT_EQ(node->scenario().RawReference(0), 0.005);
  EXPECT_NEAR(plant_->Truth().y, 0.005, 1e-4) << "the load went to the last valid target";
}

// A controller gone non-finite answers nothing more: the fault leaves the handler (nhms-ctrl
// exits 3 with it) before the command is published, and the sim's watchdog takes over.
TEST_F(ResponderOverMemq, ANonFiniteControllerStopsAnswering) {
  ControllerConfig overflowing = Config();
  overflowing.backstepping.gamma_theta = {1e300, 1e300};  // theta_hat overflows in a few periods
  overflowing.estimate_bounds = EstimateBounds{};         // where no box stops it
  const auto node = MakeControlNode("casc", "paper", overflowing);
  ControlResponder responder(transport_, channels_, *node, "casc");
  std::int64_t k = 0;
  try {
    for (; k < 200; ++k) Send(Sensor(k, 1e-3));
    FAIL() << "no RuntimeFault";
  } catch (const RuntimeFault& e) {
    EXPECT_NE(std::string(e.what()).find("went non-finite"), std::string::npos) << e.what();
  }
  ASSERT_GT(k, 0);
  ASSERT_EQ(command_log_.size(), static_cast<std::size_t>(k)) << "no answer to seq " << k;
  EXPECT_EQ(command_log_.back().seq, k - 1);
  EXPECT_EQ(responder.stats().answered, k);
}

TEST_F(ResponderOverMemq, RefusesASimAtAnotherRate) {
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponder responder(transport_, channels_, *node, "pi");
  const sensor_t first = Sensor(0);
  Send(first);
  sim_status_t at_100_hz{};
  at_100_hz.sim_session = first.sim_session;
  at_100_hz.control_period = 0.01;
  transport_.Publish(channels_.sim_status, at_100_hz);
  try {
    transport_.Drain();
    FAIL() << "a sim at 100 Hz and a controller at 200 Hz do not make a loop";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "the sim on TEST_SIM_STATUS runs a control period of 0.01 s but the controller's "
                 "is 0.005 s (control_period): run nhms-sim with --period 0.005");
  }
  EXPECT_EQ(responder.stats().answered, 1);
}

// With the valve bypassed the cascades hold their pressure-loop estimates (BypassInnerLoop): a
// controller not told so would learn from chambers that do not move, and one told so would
// not learn from a real valve.
TEST_F(ResponderOverMemq, RefusesASimWhoseInnerLoopIsNotTheOneItWasToldOf) {
  for (const bool told : {false, true}) {
    const auto node = MakeControlNode("casc", "paper", Config());
    ControlResponderOptions options;
    options.ideal_inner_loop = told;
    ControlResponder responder(transport_, channels_, *node, "casc", options);
    const sensor_t first = Sensor(0);
    Send(first);
    sim_status_t status{};
    status.sim_session = first.sim_session;
    status.control_period = 0.005;
    status.ideal_inner_loop = !told;
    transport_.Publish(channels_.sim_status, status);
    try {
      transport_.Drain();
      FAIL() << "told " << told;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string("the sim on TEST_SIM_STATUS ") + (told ? "drives" : "bypasses") +
                    " the valve but the controller was started " + (told ? "with" : "without") +
                    " --ideal-inner-loop: start both with it or both without");
    }
  }
}

// The sim declares its valve range and stroke in its status (its model's): a controller whose
// config says otherwise would clamp to one u_max while the sim's gate refuses beyond another.
TEST_F(ResponderOverMemq, RefusesASimWhoseModelIsNotItsConfigs) {
  const auto node = MakeControlNode("pi", "setpoint", Config());
  ControlResponderOptions options;
  options.follow_setpoints = true;
  options.config = &Config();
  ControlResponder responder(transport_, channels_, *node, "pi", options);
  const sensor_t first = Sensor(0);
  Send(first);
  sim_status_t status{};
  status.sim_session = first.sim_session;
  status.control_period = 0.005;
  status.u_max = 12;
  status.stroke = 0.05;
  transport_.Publish(channels_.sim_status, status);
  try {
    transport_.Drain();
    FAIL() << "a sim whose valve takes 12 V and a controller that clamps to 10 V";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'nominal_hydraulics.u_max' (10 V) must be the "
                                         "valve's u_max of the sim on TEST_SIM_STATUS (12 V)"),
              std::string::npos)
        << e.what();
  }
  status.u_max = 10;
  status.stroke = 0.03;  // shorter than the config's setpoint range
  ControlResponder second(transport_, ChannelNames("TEST2_"), *node, "pi", options);
  transport_.Publish("TEST2_SENSOR", first);
  transport_.Publish("TEST2_SIM_STATUS", status);
  try {
    transport_.Drain();
    FAIL() << "setpoints up to 48 mm on a stroke of 30 mm";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'setpoint.stroke' (0.05 m) must not exceed the stroke "
                                         "of the sim on TEST2_SIM_STATUS (0.03 m)"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ResponderOverMemq, SetpointsNeedTheSetpointScenario) {
  const auto node = MakeControlNode("pi", "paper", Config());
  ControlResponderOptions options;
  options.follow_setpoints = true;
  EXPECT_THROW(ControlResponder(transport_, channels_, *node, "pi", options), InputError);
}

}  // namespace
}  // namespace nhms
