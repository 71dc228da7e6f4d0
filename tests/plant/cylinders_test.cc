// Models with several cylinders (docs/model.md, "Cylinders"): each cylinder its own parameters and
// states, two cylinders on independent loads each the one of models/nhms.xml bit for bit in free
// motion (to 1e-12 m when both press on end stops, where MuJoCo's constraint solver takes the two
// limits as one problem); every model
// that would leave a part inert refused by nhms-sim with exit 2 and one line naming the part; the
// single-cylinder paths refuse a model of several.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/experiment/open_loop_experiment.h"
#include "nhms/experiment/voltage_schedule.h"
#include "nhms/plant/plant.h"

#include "plant_test_support.h"
#include "support/background_program.h"
#include "support/model_text.h"
#include "support/one_line_error.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms::test {
namespace {

constexpr double kPeriod = 0.005;  // s
constexpr int kPeriods = 300;      // 1.5 s

// Two different voltages through friction reversals, the overlap and pressure transients.
double VoltageA(double t) { return 2.0 * std::sin(2.0 * M_PI * 1.5 * t) + (t > 0.3 ? 1.0 : 0.0); }
double VoltageB(double t) { return t < 0.2 ? 0.0 : -3.0 * std::cos(2.0 * M_PI * 4.0 * t); }

// The largest difference of each state over two traces.
struct Differences {
  double y = 0, v = 0, z = 0, x_v = 0, w_v = 0, p = 0, force = 0;
  void Add(const PlantState& a, const PlantState& b) {
    y = std::max(y, std::abs(a.y - b.y));
    v = std::max(v, std::abs(a.v - b.v));
    z = std::max(z, std::abs(a.z - b.z));
    x_v = std::max(x_v, std::abs(a.x_v - b.x_v));
    w_v = std::max(w_v, std::abs(a.w_v - b.w_v));
    p = std::max({p, std::abs(a.p_a - b.p_a), std::abs(a.p_b - b.p_b)});
    force = std::max(
        {force, std::abs(a.f_friction - b.f_friction), std::abs(a.f_hydraulic - b.f_hydraulic)});
  }
};

// Each within 1e-12 m of the single cylinder on the same voltage.
TEST(Cylinders, TwoOnIndependentLoadsGiveEachTheSingleCylinderTrace) {
  TempDir dir;
  const auto pair = PlantFromText(dir, TwoCylinderModelText());
  ASSERT_EQ(pair->cylinders(), 2);
  EXPECT_EQ(pair->cylinder_name(0), "a");
  EXPECT_EQ(pair->cylinder_name(1), "b");
  const auto alone_a = Plant::FromFile(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml");
  const auto alone_b = Plant::FromFile(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml");
  double moved_a = 0, moved_b = 0;
  Differences a, b;
  for (int k = 0; k < kPeriods; ++k) {
    const double t = k * kPeriod;
    pair->AdvanceVoltages({VoltageA(t), VoltageB(t)}, kPeriod);
    alone_a->AdvanceVoltage(VoltageA(t), kPeriod);
    alone_b->AdvanceVoltage(VoltageB(t), kPeriod);
    a.Add(alone_a->Truth(), pair->Truth(0));
    b.Add(alone_b->Truth(), pair->Truth(1));
    moved_a = std::max(moved_a, std::abs(pair->Truth(0).y));
    moved_b = std::max(moved_b, std::abs(pair->Truth(1).y));
  }
  // Not always to the bit: these voltages drive both loads onto their end stops, and MuJoCo's
  // constraint solver solves the two active limits as one problem (one tolerance, one iteration
  // count), so a few last bits differ there (measured: 2e-17 m, 5e-9 Pa). In free motion the
  // test below asks for every bit.
  for (const Differences& d : {a, b}) {
    EXPECT_LT(d.y, 1e-12);     // m
    EXPECT_LT(d.v, 1e-12);     // m/s
    EXPECT_LT(d.z, 1e-12);     // m
    EXPECT_LT(d.x_v, 1e-12);   // normalised
    EXPECT_LT(d.w_v, 1e-9);    // 1/s
    EXPECT_LT(d.p, 1e-6);      // Pa, of 5e6
    EXPECT_LT(d.force, 1e-9);  // N
  }
  // Both moved, and differently: neither cylinder is inert, neither drives the other.
  EXPECT_GT(moved_a, 1e-3);
  EXPECT_GT(moved_b, 1e-3);
  EXPECT_NE(pair->Truth(0).y, pair->Truth(1).y);
}

// Away from the end stops nothing couples the two loads in MuJoCo's step: each cylinder's trace is
// the single cylinder's, every state bit for bit.
TEST(Cylinders, TwoOnIndependentLoadsInFreeMotionAreTheSingleCylinderBitForBit) {
  TempDir dir;
  const auto pair = PlantFromText(dir, TwoCylinderModelText());
  const auto alone_a = Plant::FromFile(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml");
  const auto alone_b = Plant::FromFile(std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml");
  const auto voltage_a = [](double t) { return 0.6 * std::sin(2.0 * M_PI * 1.5 * t); };
  const auto voltage_b = [](double t) {
    return t < 0.2 ? 0.0 : -0.5 * std::cos(2.0 * M_PI * 4 * t);
  };
  double moved_a = 0, moved_b = 0, nearest_stop = 1;
  for (int k = 0; k < 2 * kPeriods; ++k) {
    const double t = k * kPeriod;
    pair->AdvanceVoltages({voltage_a(t), voltage_b(t)}, kPeriod);
    alone_a->AdvanceVoltage(voltage_a(t), kPeriod);
    alone_b->AdvanceVoltage(voltage_b(t), kPeriod);
    for (const auto& [alone, cylinder] :
         {std::pair{alone_a.get(), 0}, std::pair{alone_b.get(), 1}}) {
      const PlantState want = alone->Truth(), got = pair->Truth(cylinder);
      ASSERT_EQ(got.y, want.y) << "cylinder " << cylinder << " at t = " << t;
      ASSERT_EQ(got.v, want.v);
      ASSERT_EQ(got.z, want.z);
      ASSERT_EQ(got.x_v, want.x_v);
      ASSERT_EQ(got.w_v, want.w_v);
      ASSERT_EQ(got.p_a, want.p_a);
      ASSERT_EQ(got.p_b, want.p_b);
      ASSERT_EQ(got.f_friction, want.f_friction);
      ASSERT_EQ(got.f_hydraulic, want.f_hydraulic);
    }
    moved_a = std::max(moved_a, std::abs(pair->Truth(0).y));
    moved_b = std::max(moved_b, std::abs(pair->Truth(1).y));
    nearest_stop = std::min(
        {nearest_stop, 0.05 - std::abs(pair->Truth(0).y), 0.05 - std::abs(pair->Truth(1).y)});
  }
  EXPECT_GT(moved_a, 1e-3);  // m: both moved through reversals...
  EXPECT_GT(moved_b, 1e-4);
  EXPECT_GT(nearest_stop, 5e-3);  // m: ...and never came near an end stop
}

TEST(Cylinders, EachCylinderHasItsOwnParameters) {
  TempDir dir;
  std::string text = TwoCylinderModelText();
  text = WithNumeric(text, "b/supply_pressure", "70e5");
  const auto plant = PlantFromText(dir, text);
  EXPECT_EQ(plant->parameters(0).supply_pressure, 100e5);
  EXPECT_EQ(plant->parameters(1).supply_pressure, 70e5);
  // The initial state is each cylinder's own: p_A = p_B = p_S / 2.
  EXPECT_EQ(plant->Truth(0).p_a, 50e5);
  EXPECT_EQ(plant->Truth(1).p_a, 35e5);

  const auto heavier = Plant::FromFile(dir.Write("two.xml", TwoCylinderModelText()),
                                       {{"b/mass", ParameterOverride::Kind::kFactor, 2}});
  EXPECT_EQ(heavier->parameters(0).mass, 41.0);
  EXPECT_EQ(heavier->parameters(1).mass, 82.0);
  EXPECT_EQ(ModelParameter(heavier->model(), "b/mass", "two.xml"), 82.0);
}

// Sense, Truth(), parameters(), AdvanceVoltage, AdvanceLoadPressure, SetState: one cylinder only.
TEST(Cylinders, SingleCylinderCallsRefuseSeveral) {
  TempDir dir;
  const auto plant = PlantFromText(dir, TwoCylinderModelText());
  const auto refused = [](const auto& call) {
    try {
      call();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  for (const std::string& error :
       {refused([&] { plant->Sense(); }), refused([&] { plant->Truth(); }),
        refused([&] { plant->parameters(); }), refused([&] { plant->AdvanceVoltage(1, kPeriod); }),
        refused([&] { plant->AdvanceLoadPressure(1e5, kPeriod); }),
        refused([&] { plant->SetState({}); })}) {
    EXPECT_NE(error.find("the model has 2 cylinders ('a', 'b')"), std::string::npos) << error;
    EXPECT_NE(error.find("nhms-sim --open-loop"), std::string::npos) << error;
  }
  EXPECT_EQ(plant->time(), 0.0);  // nothing stepped
}

TEST(Cylinders, OpenLoopHasOneVoltageColumnPerCylinderAndOneStateColumnEach) {
  TempDir dir;
  const auto plant = PlantFromText(dir, TwoCylinderModelText());
  EXPECT_EQ(VoltageColumns(*plant), (std::vector<std::string>{"a", "b"}));
  // Columns in any order; a missing, repeated or single-cylinder header is refused.
  std::istringstream swapped("t,b,a\n0,-1,2\n");
  const VoltageSchedule schedule =
      VoltageSchedule::FromCsv(swapped, "in.csv", VoltageColumns(*plant));
  EXPECT_EQ(schedule.rows()[0].u, (std::vector<double>{2, -1}));
  for (const char* header : {"t,u", "t,a", "t,a,a", "t,a,b,c"}) {
    std::istringstream in(std::string(header) + "\n0,1,1\n");
    try {
      VoltageSchedule::FromCsv(in, "in.csv", VoltageColumns(*plant));
      ADD_FAILURE() << header << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("in.csv:1: the header must be 't,a,b'"),
                std::string::npos)
          << e.what();
    }
  }

  std::istringstream in("t,a,b\n0,2,-2\n0.1,0,0\n");
  std::ostringstream out;
  RunOpenLoopExperiment(*plant, VoltageSchedule::FromCsv(in, "in.csv", VoltageColumns(*plant)), {},
                        out);
  const std::string text = out.str();
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header,
            "t,a/y,a/v,a/z,a/x_v,a/w_v,a/p_a,a/p_b,a/f_friction,a/f_hydraulic,"
            "b/y,b/v,b/z,b/x_v,b/w_v,b/p_a,b/p_b,b/f_friction,b/f_hydraulic");
  // The last row: a moved forward on +2 V, b back on -2 V, by the same amount (mirror symmetry).
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  std::vector<double> values;
  std::istringstream fields(last);
  for (std::string field; std::getline(fields, field, ',');) values.push_back(std::stod(field));
  ASSERT_EQ(values.size(), 19u);
  EXPECT_DOUBLE_EQ(values[0], 0.1);
  EXPECT_GT(values[1], 1e-3);
  EXPECT_NEAR(values[10], -values[1], 1e-12);
}

// nhms-sim on a model that would leave a part inert: exit 2, one line naming the cylinder and
// the part.
class CylinderInput : public ::testing::Test {
 protected:
  ProgramResult Sim(const std::string& model, const std::string& csv = "t,a,b\n0,1,1\n0.05,0,0\n") {
    model_path_ = dir_.Write("model.xml", model);
    return RunToEnd(BinPath("nhms-sim"),
                    {"--model", model_path_, "--open-loop", dir_.Write("in.csv", csv), "--output",
                     dir_.Path("out.csv")});
  }
  void ExpectRefused(const std::string& model, const std::vector<std::string>& fragments,
                     const std::string& csv = "t,a,b\n0,1,1\n0.05,0,0\n") {
    std::vector<std::string> all = fragments;
    all.push_back(model_path_ = dir_.Path("model.xml"));
    ExpectOneLineError(Sim(model, csv), "nhms-sim", 2, all);
  }

  // The actuator line of part `part` in TwoCylinderModelText().
  static std::string ActuatorLine(const std::string& part, const std::string& joint) {
    return "<general name=\"" + part + "\" joint=\"" + joint +
           "\" dyntype=\"user\" gainprm=\"0\" ctrllimited=\"false\"/>";
  }

  TempDir dir_;
  std::string model_path_;
};

TEST_F(CylinderInput, TheTwoCylinderModelRuns) {
  ASSERT_EQ(Sim(TwoCylinderModelText()).exit_code(), 0);
  EXPECT_EQ(ReadFile(dir_.Path("out.csv")).rfind("t,a/y,a/v,", 0), 0u);
}

TEST_F(CylinderInput, ACylinderWithAPartMissingIsRefused) {
  ExpectRefused(Replace(TwoCylinderModelText(), ActuatorLine("b/pressure_b", "b/piston"), ""),
                {"cylinder 'b': missing actuator 'b/pressure_b'"});
  ExpectRefused(Replace(TwoCylinderModelText(), ActuatorLine("a/lugre_bristle", "a/piston"), ""),
                {"cylinder 'a': missing actuator 'a/lugre_bristle'"});
  ExpectRefused(Replace(TwoCylinderModelText(), "<numeric name=\"b/area\" data=\"946e-6\"/>", ""),
                {"cylinder 'b': missing custom numeric 'b/area'"});
}

TEST_F(CylinderInput, ACylinderSplitOverJointsIsRefused) {
  ExpectRefused(Replace(TwoCylinderModelText(), ActuatorLine("b/pressure_b", "b/piston"),
                        ActuatorLine("b/pressure_b", "a/piston")),
                {"cylinder 'b': actuator 'b/pressure_b' is on joint 'a/piston'",
                 "actuator 'b/lugre_bristle' on joint 'b/piston'"});
}

TEST_F(CylinderInput, NumericsOfACylinderWithoutActuatorsAreRefused) {
  ExpectRefused(
      Replace(DefaultModelText(), "<custom>", "<custom><numeric name=\"c/area\" data=\"946e-6\"/>"),
      {"custom numeric 'c/area' is of cylinder 'c', which has no actuators"}, "t,u\n0,1\n");
  ExpectRefused(Replace(TwoCylinderModelText(), "<custom>",
                        "<custom><numeric name=\"area\" data=\"946e-6\"/>"),
                {"custom numeric 'area' names no cylinder", "'a', 'b'"});
}

TEST_F(CylinderInput, AnActuatorThatIsNoPartIsRefused) {
  ExpectRefused(Replace(DefaultModelText(), "<actuator>",
                        "<actuator><motor name=\"friction_force\" joint=\"piston\"/>"),
                {"actuator 'friction_force' is no part of a cylinder"}, "t,u\n0,1\n");
  ExpectRefused(Replace(TwoCylinderModelText(), ActuatorLine("b/spool_rate", "b/piston"),
                        ActuatorLine("b/spool_rat", "b/piston")),
                {"actuator 'b/spool_rat' is no part of a cylinder"});
}

TEST_F(CylinderInput, AnUnnamedCylinderBesideNamedOnesOrTwoOnOneJointAreRefused) {
  const std::string two = TwoCylinderModelText();
  const std::string unnamed =
      Replace(two, "</actuator>", ActuatorLine("lugre_bristle", "a/piston") + "</actuator>");
  ExpectRefused(unnamed,
                {"actuator 'lugre_bristle' is of no named cylinder, beside cylinders 'a', 'b'"});
  const std::string shared = ReplaceAll(two, "joint=\"b/piston\"", "joint=\"a/piston\"");
  ExpectRefused(shared, {"cylinders 'a' and 'b' are both on joint 'a/piston'"});
}

TEST_F(CylinderInput, TheScheduleNeedsOneColumnPerCylinder) {
  ExpectOneLineError(Sim(TwoCylinderModelText(), "t,u\n0,1\n"), "nhms-sim", 2,
                     {"in.csv:1: the header must be 't,a,b'"});
  ExpectOneLineError(Sim(TwoCylinderModelText(), "t,a,b\n0,1\n"), "nhms-sim", 2,
                     {"in.csv:2: expected 3 fields 't,a,b' (got 2)"});
  ExpectOneLineError(Sim(TwoCylinderModelText(), "t,a,b\n0,1,2000\n"), "nhms-sim", 2,
                     {"in.csv:2: |b| must be <= 1000 V"});
}

// The closed loop drives one cylinder: nhms-run refuses a model of several before it runs.
TEST_F(CylinderInput, TheClosedLoopRefusesSeveral) {
  const std::string model = dir_.Write("two.xml", TwoCylinderModelText());
  ExpectOneLineError(RunToEnd(BinPath("nhms-run"), {"--model", model, "--scenario", "paper",
                                                    "--controller", "pi", "--transport", "inproc"}),
                     "nhms-run", 2, {model, "the model has 2 cylinders ('a', 'b')"});
}

}  // namespace
}  // namespace nhms::test
