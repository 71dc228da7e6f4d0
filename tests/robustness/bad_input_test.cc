// The bad-input suite: every kind of bad input a user can hand nhms, each ending in one line that
// names the thing and the right exit code (2 for input, 3 for a run that diverges), or, for live
// traffic, counted and survived with nothing applied to the valve. The real programs run from
// NHMS_BIN_DIR. One test per case; where a case is tested elsewhere already it lives there:
//
//   MJCF parameter unknown             tests/plant/sim_input_test.cc   SimInput.UnknownParameter
//   MJCF parameter missing             tests/plant/sim_input_test.cc   SimInput.MissingParameter
//   MJCF parameter non-finite          tests/plant/sim_input_test.cc   SimInput.NonFiniteParameter
//   MJCF parameter out of range        tests/plant/sim_input_test.cc SimInput.NonPositiveParameters
//   MJCF parameter duplicated          here                            DuplicatedParameter
//   model without its joint            tests/plant/sim_input_test.cc   SimInput.MissingJoint
//   model without one actuator         tests/plant/sim_input_test.cc   SimInput.MissingActuator
//   model without any actuator         here                            ModelWithoutActuators
//   malformed model file               tests/plant/sim_input_test.cc   SimInput.MalformedModelFile
//   malformed CSV (rows, NaN, order)   tests/plant/sim_input_test.cc   SimInput.MalformedCsvRows
//   truncated CSV                      here                            CsvCutAnywhere
//   malformed YAML (library)           tests/control/controller_config_test.cc
//                                        ControllerConfig.MalformedAndTruncatedYamlGiveTheLine
//   malformed YAML (program)           here                            MalformedYamlQuotingANewline
//   truncated YAML (program)           here                            YamlCutAnywhere
//   malformed sweep spec, unknown      tests/sweep/sweep_program_test.cc
//     override or sensor parameter       SweepProgram.ABadSpecIsOneLineNamingTheFileAndTheKey
//   unknown or out-of-range override   tests/plant/plant_overrides_test.cc
//                                        PlantOverrides.AnUnknownNameIsRefusedNamingIt
//   sensor noise negative, non-finite  tests/plant/sensor_parameters_test.cc
//                                        SensorParameters.NegativeOrNonFiniteValuesAreRefused
//   empty, garbage or missing log      tests/monitor/report_test.cc
//                                        ReportTest.EmptyGarbageAndMissingFilesExitWith2NamingThem
//   truncated log (read to the cut)    tests/monitor/report_test.cc
//                                        ReportTest.ALogCutInsideAnEventIsReadToTheEventBefore...
//   diverging plant (nhms-sim)         tests/plant/sim_input_test.cc
//                                        SimInput.DivergingStateStopsWithTimeAndState
//   diverging plant (nhms-run)         divergence_test.cc (in process and over LCM)
//   NaN, infinite, out-of-range u      tests/apps/lcm_realtime_test.cc (the real nhms-sim over
//   udpm)
//     over LCM                           RealtimeLoopTest.BadCommandsAndAFloodNeverReachTheValve;
//                                      lockstep: tests/apps/nodes_test.cc
//                                        LoopOverMemq.LockstepNeverAppliesARefusedCommand
//   bytes that do not decode (cut,     tests/apps/lcm_realtime_test.cc
//     padded, other type, noise)         RealtimeLoopTest.BadCommandsAndAFloodNeverReachTheValve;
//                                      tests/transport/subscription_test.cc
//                                        MemqTest.CountsBytesThatDoNotDecodeAndKeepsTheLatestGoodMessage
//   bytes that do not decode (string   undecodable_message_test.cc (every type with a string);
//     length that cannot be one)       live_traffic_test.cc (the real nhms-sim and nhms-ctrl)
//   commands at 20x the rate           tests/apps/lcm_realtime_test.cc
//                                        RealtimeLoopTest.BadCommandsAndAFloodNeverReachTheValve
//   message key file open to others,   here                            KeyFileOpenToOthers...
//     not a key, in no directory
//   forged messages (no key)           tests/apps/impersonation_test.cc
//                                        ImpersonationTest.AForgerWithoutTheKey...
//   a second controller, sim or        tests/apps/isolation_test.cc
//     nhms-run on a live pair's          IsolationTest.ASecondControllerSimOrRunIsRefused...
//     channels; a foreign controller's   (the real programs over udpm); lockstep:
//     commands                           tests/apps/nodes_test.cc
//                                        LoopOverMemq.AForeignControllerIsCountedAndNamed...
//   an output that is an input (any     outputs_and_limits_test.cc
//     path), a device, a directory        OutputsNeverOverwriteInputs.*
//   a failed write (stdout, a file)     outputs_and_limits_test.cc  WriteFailuresAreFaults.*
//   a file that never ends, a           outputs_and_limits_test.cc  BoundedInputs.*
//     directory, a grid, a timestep,
//     sensor noise or r out of range
//   a number flag out of its bounds     exit_code_contract_test.cc  EveryFloatFlagHasBothBounds
//   a stray packet in a log, a status   outputs_and_limits_test.cc  SmallerItems.*
//     without u_max, a long CSV line

#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "nhms/control/controller_config.h"
#include "nhms/core/errors.h"

#include "support/background_program.h"
#include "support/model_text.h"
#include "support/one_line_error.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms::robustness {
namespace {

using test::BinPath;
using test::DefaultModelText;
using test::ExpectOneLineError;
using test::ProgramResult;
using test::ReadFile;
using test::Replace;
using test::RunToEnd;
using test::TempDir;

const std::string kValidCsv = "t,u\n0,1\n0.05,-1.5\n";

class BadInput : public ::testing::Test {
 protected:
  // nhms-sim's open-loop experiment on model text `model` and schedule text `csv`.
  ProgramResult Sim(const std::string& model, const std::string& csv = kValidCsv) {
    model_path_ = dir_.Write("model.xml", model);
    csv_path_ = dir_.Write("in.csv", csv);
    return RunToEnd(BinPath("nhms-sim"), {"--model", model_path_, "--open-loop", csv_path_,
                                          "--output", dir_.Path("out.csv")});
  }
  // nhms-run of the pi controller for one period on controller config text `yaml`.
  ProgramResult Run(const std::string& yaml) {
    config_path_ = dir_.Write("controllers.yaml", yaml);
    return RunToEnd(BinPath("nhms-run"), {"--config", config_path_, "--controller", "all",
                                          "--duration", "0.005", "--json"});
  }

  TempDir dir_;
  std::string model_path_, csv_path_, config_path_;
};

// MuJoCo's compiler refuses a second <numeric> of the same name and says which; one numeric
// with several values is refused by the plant.
TEST_F(BadInput, DuplicatedParameter) {
  const std::string leakage = "<numeric name=\"leakage\" data=\"2e-12\"/>";
  ExpectOneLineError(Sim(Replace(DefaultModelText(), leakage,
                                 leakage + "<numeric name=\"leakage\" data=\"3e-12\"/>")),
                     "nhms-sim", 2, {model_path_, "repeated name", "leakage"});
  ExpectOneLineError(
      Sim(Replace(DefaultModelText(), leakage, "<numeric name=\"leakage\" data=\"2e-12 3e-12\"/>")),
      "nhms-sim", 2, {model_path_, "custom numeric 'leakage' must hold one value (got 2)"});
}

// The bare load, as mujoco-simulate would load it: no plugin has anything to act on.
TEST_F(BadInput, ModelWithoutActuators) {
  const std::string bare =
      std::regex_replace(DefaultModelText(), std::regex("<actuator>[^]*</actuator>"), "");
  ASSERT_EQ(bare.find("<general"), std::string::npos);
  ExpectOneLineError(Sim(bare), "nhms-sim", 2, {model_path_, "missing actuator 'lugre_bristle'"});
}

// A message key that others may read, that is no key, whose directory is missing, or given with
// --insecure: each rig program refuses it before it opens LCM (exit 2, naming the file), and
// --insecure needs two processes.
TEST_F(BadInput, KeyFileOpenToOthersNotAKeyOrNowhere) {
  const std::string open_to_all = dir_.Write("open.key", std::string(64, 'a') + "\n");
  chmod(open_to_all.c_str(), 0644);
  const std::string not_a_key = dir_.Write("short.key", "secret\n");
  chmod(not_a_key.c_str(), 0600);
  const std::string nowhere = dir_.Path("no/such/dir/key");
  const std::vector<std::pair<std::string, std::vector<std::string>>> programs = {
      {"nhms-sim", {"--mode", "lockstep", "--duration", "0.01"}},
      {"nhms-ctrl", {"--controller", "pi"}},
      {"nhms-setpoint", {"5"}}};
  for (const auto& entry : programs) {
    const std::string& program = entry.first;
    const std::vector<std::string>& args = entry.second;
    const auto with = [&](const std::vector<std::string>& more) {
      std::vector<std::string> all = args;
      all.insert(all.end(), more.begin(), more.end());
      return RunToEnd(BinPath(program), all);
    };
    ExpectOneLineError(with({"--key", open_to_all}), program, 2,
                       {"key file " + open_to_all, "mode 0644", "chmod 600"});
    const ProgramResult short_key = with({"--key", not_a_key});
    ExpectOneLineError(short_key, program, 2,
                       {"key file " + not_a_key, "does not hold a message key"});
    EXPECT_EQ(short_key.err.find("secret"), std::string::npos) << "a key file is never echoed";
    ExpectOneLineError(with({"--key", nowhere}), program, 2,
                       {"key file " + nowhere, "does not exist"});
    ExpectOneLineError(with({"--key", not_a_key, "--insecure"}), program, 2, {"--insecure"});
  }
  ExpectOneLineError(RunToEnd(BinPath("nhms-run"), {"--insecure", "--duration", "0.01"}),
                     "nhms-run", 2, {"--insecure", "--transport lcm"});
}

// A schedule cut off after any byte either still is a schedule (it runs) or is refused with
// the file and the line: never a crash, a silent default or a half-read row.
TEST_F(BadInput, CsvCutAnywhere) {
  // Cut after "0.05,-1", "0.05,-1." or "0.05,-1.5": a whole schedule. "t,u\n0,1" is a row too,
  // but an experiment that ends at t = 0 s is refused as well.
  const std::set<std::size_t> complete = {15, 16, 17};
  for (std::size_t length = 0; length < kValidCsv.size(); ++length) {
    const std::string cut = kValidCsv.substr(0, length);
    SCOPED_TRACE("first " + std::to_string(length) + " bytes: '" + cut + "'");
    const ProgramResult run = Sim(DefaultModelText(), cut);
    if (complete.count(length)) {
      EXPECT_EQ(run.exit_code(), 0) << run.err;
      EXPECT_EQ(run.err, "");
    } else {
      ExpectOneLineError(run, "nhms-sim", 2, {csv_path_});
    }
  }
}

// A malformed-YAML message quotes the file's own characters; one of them a newline (found by
// fuzz/controller_config_fuzz.cc). The program and the library both keep it on one line.
TEST_F(BadInput, MalformedYamlQuotingANewline) {
  const std::string text = std::string("aa: 2&xlomc:1\x0f\0\n", 16);
  const ProgramResult run = Run(text);
  ExpectOneLineError(run, "nhms-run", 2, {config_path_ + ":2:1: malformed YAML"});
  EXPECT_EQ(run.out, "");
  try {
    ParseControllerConfig(text, "cfg.yaml");
    ADD_FAILURE() << "parsed";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\\x0a"), std::string::npos) << e.what();
  }
}

// The shipped config cut after each setting and in the middle of each value: every key is
// required, so a cut config is refused naming the file, unless the cut only shortened the
// padding after the last value.
TEST_F(BadInput, YamlCutAnywhere) {
  const std::string text = ReadFile(std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml");
  std::vector<std::size_t> cuts;
  for (std::size_t start = 0, end; start < text.size(); start = end + 1) {
    end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::size_t first = text.find_first_not_of(' ', start);
    const std::size_t colon = text.find(':', start);
    if (first >= end || text[first] == '#' || colon >= end) continue;  // no setting here
    cuts.push_back(colon + 1 + (end - colon) / 2);                     // in the middle of its value
    if (end + 1 < text.size()) cuts.push_back(end + 1);  // after the line (not the whole file)
  }
  ASSERT_GE(cuts.size(), 70u);
  int ran = 0;
  for (std::size_t cut : cuts) {
    SCOPED_TRACE("cut at byte " + std::to_string(cut) + " after '" +
                 text.substr(text.rfind('\n', cut - 1) + 1, cut - text.rfind('\n', cut - 1) - 1) +
                 "'");
    const ProgramResult run = Run(text.substr(0, cut));
    if (run.exit_code() == 0) {
      ++ran;
      continue;
    }
    ExpectOneLineError(run, "nhms-run", 2, {config_path_});
    EXPECT_EQ(run.out, "");
  }
  EXPECT_LE(ran, 1);  // at most a cut in the last line that leaves a valid number
}

}  // namespace
}  // namespace nhms::robustness
