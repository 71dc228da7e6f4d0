// nhms-sim on bad input: exit code 2 and one line naming the thing and where; a diverging plant:
// exit code 3 with the time and the state. Runs the real program on files in a temp directory.

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "plant_test_support.h"
#include "support/background_program.h"
#include "support/model_text.h"
#include "support/one_line_error.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms::test {
namespace {

using test::DefaultModelText;
using test::ProgramResult;
using test::ReadFile;
using test::Replace;
using test::ReplaceAll;
using test::TempDir;
using test::WithNumeric;

// The real nhms-sim, run to its end.
ProgramResult RunSim(const std::vector<std::string>& args) {
  return test::RunToEnd(test::BinPath("nhms-sim"), args);
}

// nhms-sim's way of refusing bad input.
void ExpectOneLineError(const ProgramResult& run, int code,
                        const std::vector<std::string>& fragments) {
  test::ExpectOneLineError(run, "nhms-sim", code, fragments);
}

class SimInput : public ::testing::Test {
 protected:
  // Runs an open-loop experiment of model text `model` on schedule text `csv`.
  ProgramResult Sim(const std::string& model, const std::string& csv = "t,u\n0,1\n0.05,0\n") {
    model_path_ = dir_.Write("model.xml", model);
    csv_path_ = dir_.Write("in.csv", csv);
    return RunSim(
        {"--model", model_path_, "--open-loop", csv_path_, "--output", dir_.Path("out.csv")});
  }
  ProgramResult SimCsv(const std::string& csv) { return Sim(DefaultModelText(), csv); }

  TempDir dir_;
  std::string model_path_, csv_path_;
};

TEST_F(SimInput, MissingParameter) {
  const std::string text =
      Replace(DefaultModelText(), "<numeric name=\"bulk_modulus\" data=\"7.0e8\"/>", "");
  ExpectOneLineError(Sim(text), 2, {model_path_, "missing custom numeric 'bulk_modulus'"});
}

TEST_F(SimInput, UnknownParameter) {
  const std::string text = Replace(DefaultModelText(), "<custom>",
                                   "<custom><numeric name=\"bulk_modulos\" data=\"7e8\"/>");
  ExpectOneLineError(Sim(text), 2, {model_path_, "unknown custom numeric 'bulk_modulos'"});
}

TEST_F(SimInput, NonFiniteParameter) {
  for (const char* bad : {"nan", "inf", "-inf"}) {
    ExpectOneLineError(Sim(WithNumeric(DefaultModelText(), "flow_gain", bad)), 2,
                       {model_path_, "custom numeric 'flow_gain' must be finite"});
  }
}

TEST_F(SimInput, NonPositiveParameters) {
  for (const char* name : {"area", "volume_a0", "volume_b0", "bulk_modulus", "supply_pressure",
                           "u_max", "transition_pressure", "sigma0", "v_stribeck"}) {
    for (const char* bad : {"0", "-1"}) {
      ExpectOneLineError(Sim(WithNumeric(DefaultModelText(), name, bad)), 2,
                         {model_path_, std::string("custom numeric '") + name + "' must be > 0"});
    }
  }
  ExpectOneLineError(Sim(WithNumeric(DefaultModelText(), "leakage", "-1e-12")), 2,
                     {model_path_, "custom numeric 'leakage' must be >= 0"});
  ExpectOneLineError(Sim(WithNumeric(DefaultModelText(), "overlap", "1")), 2,
                     {model_path_, "custom numeric 'overlap' must be in [0, 1)"});
  ExpectOneLineError(Sim(WithNumeric(DefaultModelText(), "volume_a0", "1e-5")), 2,
                     {model_path_, "'volume_a0' must exceed area * stroke"});
}

TEST_F(SimInput, NonPositiveMass) {
  ExpectOneLineError(Sim(Replace(DefaultModelText(), "mass=\"41\"", "mass=\"0\"")), 2,
                     {model_path_, "mass"});
  ExpectOneLineError(Sim(Replace(DefaultModelText(), "mass=\"41\"", "mass=\"-41\"")), 2,
                     {model_path_, "mass"});
}

// The cylinder's joint is the one its actuators act on, whatever its name; it must be a slide.
TEST_F(SimInput, CylinderJoint) {
  const std::string csv = "t,u\n0,1\n0.05,0\n";
  ASSERT_EQ(Sim(DefaultModelText(), csv).exit_code(), 0);
  const std::string piston = ReadFile(dir_.Path("out.csv"));
  ASSERT_EQ(Sim(ReplaceAll(DefaultModelText(), "\"piston\"", "\"rod\""), csv).exit_code(), 0);
  EXPECT_EQ(ReadFile(dir_.Path("out.csv")), piston);
  ExpectOneLineError(Sim(Replace(DefaultModelText(), "type=\"slide\"", "type=\"hinge\"")), 2,
                     {model_path_, "joint 'piston' must be a slide joint"});
}

TEST_F(SimInput, MissingActuator) {
  const std::string text =
      Replace(DefaultModelText(),
              "<general name=\"pressure_b\" joint=\"piston\" dyntype=\"user\" gainprm=\"0\" "
              "ctrllimited=\"false\"/>",
              "");
  ExpectOneLineError(Sim(text), 2, {model_path_, "missing actuator 'pressure_b'"});
}

TEST_F(SimInput, MisconfiguredActuator) {
  const std::string text =
      Replace(DefaultModelText(),
              "<general name=\"spool_position\" joint=\"piston\" dyntype=\"user\" gainprm=\"0\"",
              "<general name=\"spool_position\" joint=\"piston\" dyntype=\"user\" gainprm=\"1\"");
  ExpectOneLineError(Sim(text), 2, {model_path_, "actuator 'spool_position' must have gaintype"});
}

// The plugins run in mjcb_passive and write act_dot themselves: both flags are part of the model.
TEST_F(SimInput, ActuationAndPassiveFlags) {
  ExpectOneLineError(Sim(Replace(DefaultModelText(), "actuation=\"disable\"", "")), 2,
                     {model_path_, "option flag actuation must be \"disable\""});
  ExpectOneLineError(Sim(Replace(DefaultModelText(), "actuation=\"disable\"",
                                 "actuation=\"disable\" passive=\"disable\"")),
                     2, {model_path_, "option flag passive must stay enabled"});
}

TEST_F(SimInput, MalformedModelFile) {
  ExpectOneLineError(Sim("<mujoco><worldbody><body></mujoco>"), 2, {model_path_});
  ExpectOneLineError(
      RunSim({"--model", dir_.Path("absent.xml"), "--open-loop",
              dir_.Write("in.csv", "t,u\n0,1\n1,0\n"), "--output", dir_.Path("out.csv")}),
      2, {dir_.Path("absent.xml"), "cannot read the model file"});
}

TEST_F(SimInput, MalformedCsvRows) {
  struct Case {
    const char* csv;
    const char* where;
    const char* what;
  };
  const Case cases[] = {
      {"", "", "empty file"},
      {"0,1\n1,0\n", ":1:", "the header must be 't,u'"},
      {"time,volt\n0,1\n", ":1:", "the header must be 't,u'"},
      {"t,u\n", "", "no rows after the header"},
      {"t,u\n0,1\n0.5\n", ":3:", "expected 2 fields"},
      {"t,u\n0,1\n0.5,1,2\n", ":3:", "expected 2 fields"},
      {"t,u\n0,1\nabc,1\n", ":3:", "t 'abc' is not a number"},
      {"t,u\n0,1\n0.5,2V\n", ":3:", "u '2V' is not a number"},
      {"t,u\n0,1\n0.5,\n", ":3:", "u '' is not a number"},
      {"t,u\n0,nan\n", ":2:", "u must be finite"},
      {"t,u\n0,1\n0.5,inf\n", ":3:", "u must be finite"},
      {"t,u\ninf,1\n", ":2:", "t must be finite"},
      {"t,u\n-0.1,1\n", ":2:", "t must be >= 0"},
      {"t,u\n0,1\n0.2,0\n0.1,1\n", ":4:", "t must increase strictly"},
      {"t,u\n0,1\n0.2,0\n0.2,1\n", ":4:", "t must increase strictly"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.csv);
    ExpectOneLineError(SimCsv(c.csv), 2, {csv_path_ + c.where, c.what});
  }
}

// A voltage in the CSV that is not finite never reaches the plant (above); the plant refuses it
// too (Numerics.NonFiniteCommandsAreRefused). Here: bad flags.
TEST_F(SimInput, BadFlags) {
  const std::string csv = dir_.Write("in.csv", "t,u\n0,1\n0.1,0\n");
  const std::string out = dir_.Path("out.csv");
  ExpectOneLineError(RunSim({"--open-loop", csv, "--output", out, "--rate", "300"}), 2,
                     {"control rate 300 Hz", "not a whole number of the model's MuJoCo timesteps"});
  ExpectOneLineError(RunSim({"--open-loop", csv, "--output", out, "--rate", "0"}), 2, {"--rate"});
  ExpectOneLineError(RunSim({"--open-loop", csv, "--output", out, "--rate", "abc"}), 2, {"--rate"});
  ExpectOneLineError(RunSim({"--open-loop", csv}), 2, {"--output"});
  ExpectOneLineError(RunSim({"--open-loop", csv, "--output", out, "--bogus"}), 2, {"--bogus"});
  ExpectOneLineError(RunSim({"--open-loop", csv, "--output", dir_.Path("no/such/dir/out.csv")}), 2,
                     {"no/such/dir/out.csv", "cannot write"});
  ExpectOneLineError(RunSim({"--open-loop", csv, "--output", out, "--mode", "lockstep"}), 2,
                     {"--mode"});
  const ProgramResult help = RunSim({"--help"});
  EXPECT_EQ(help.exit_code(), 0);
  EXPECT_NE(help.out.find("--open-loop"), std::string::npos);
}

// A plant made too stiff for its step (bulk modulus 1e6 times larger: the hydraulic mode at
// ~1.6e5 rad/s, far outside RK4's stability region at 0.25 ms) diverges: exit 3, one line with
// the time and the last finite state.
TEST_F(SimInput, DivergingStateStopsWithTimeAndState) {
  const ProgramResult run =
      Sim(WithNumeric(DefaultModelText(), "bulk_modulus", "7e14"), "t,u\n0,2\n0.5,2\n");
  ExpectOneLineError(
      run, 3,
      {"t=", " s: ", "last finite state at t=", "y=", "v=", "z=", "x_v=", "w_v=", "p_a=", "p_b="});
}

// The program's output: one row per control period with the docs/interfaces.md header, and the same
// experiment twice gives the same bytes.
TEST_F(SimInput, OpenLoopOutputIsPerPeriodAndRepeatable) {
  const std::string csv = dir_.Write("in.csv", "t,u\n0,2\n0.25,-2\n0.5,0\n");
  const std::string first = dir_.Path("first.csv"), second = dir_.Path("second.csv");
  ASSERT_EQ(RunSim({"--open-loop", csv, "--output", first}).exit_code(), 0);
  ASSERT_EQ(RunSim({"--open-loop", csv, "--output", second}).exit_code(), 0);
  const std::string text = ReadFile(first);
  EXPECT_EQ(text, ReadFile(second));
  EXPECT_EQ(text.rfind("t,y,v,z,x_v,w_v,p_a,p_b,f_friction,f_hydraulic\n0,0,0,0,0,0,", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 101);  // header, t = 0 .. 0.5 s
  EXPECT_NE(text.find("\n0.5,"), std::string::npos);
}

}  // namespace
}  // namespace nhms::test
