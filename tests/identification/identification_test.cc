// Parameters of synthetic rigs recovered from closed-loop excitation logs (issue 24): each rig is
// the shipped model with five parameters changed by tens of percent, not told to the fitter, and
// realistic sensors (1 um position quantum, 0.05 bar pressure noise). The PI holds the load while
// a multisine excites it; the run is logged over LCM as nhms-run --log does, and nhms-identify's
// fit reads that log. A parameter the record cannot determine is reported as such.

#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "nhms/control/controller_config.h"
#include "nhms/core/project_files.h"
#include "nhms/excitation/excitation_signal.h"
#include "nhms/excitation/excited_controller.h"
#include "nhms/excitation/multisine.h"
#include "nhms/excitation/prbs.h"
#include "nhms/experiment/closed_loop.h"
#include "nhms/experiment/simulated_time_log.h"
#include "nhms/identification/fit.h"
#include "nhms/identification/record.h"
#include "nhms/identification/replay.h"
#include "nhms/plant/plant.h"
#include "nhms/transport/event_log_writer.h"

#include "support/background_program.h"
#include "support/temp_dir.h"

namespace nhms {
namespace {

const std::string kShipped = std::string(NHMS_SOURCE_DIR) + "/models/nhms.xml";

struct Rig {
  const char* name;
  double flow_gain, bulk_modulus, f_coulomb, sigma2, mass;  // factors on the shipped values
  unsigned sensor_seed;
};

// The realistic sensors of models/nhms.xml's comment.
PlantOverrides RigOverrides(const Rig& rig) {
  using K = ParameterOverride::Kind;
  return {{"flow_gain", K::kFactor, rig.flow_gain},
          {"bulk_modulus", K::kFactor, rig.bulk_modulus},
          {"f_coulomb", K::kFactor, rig.f_coulomb},
          {"sigma2", K::kFactor, rig.sigma2},
          {"mass", K::kFactor, rig.mass},
          {"sensor_position_quantum", K::kValue, 1e-6},
          {"sensor_pressure_std", K::kValue, 5e3},
          {"sensor_seed", K::kValue, static_cast<double>(rig.sensor_seed)}};
}

std::string WriteExcitation(const test::TempDir& dir, const std::string& name,
                            const ExcitationSignal& signal) {
  std::ofstream out(dir.Path(name));
  WriteExcitationCsv(signal, "u", out);
  return dir.Path(name);
}

// The PI holding y = 0 (setpoint scenario, no setpoints) with the excitation on its voltage, the
// run logged as nhms-run --log logs it.
std::string LogExperiment(const test::TempDir& dir, const std::string& name, const Rig& rig,
                          const std::string& excitation, double duration_s) {
  const auto plant = Plant::FromFile(kShipped, RigOverrides(rig));
  const ControllerConfig config = LoadControllerConfig(DefaultControllerConfigPath());
  const auto node = MakeExcitedControlNode("pi", "setpoint", config, excitation);
  const std::string path = dir.Path(name);
  EventLogWriter log(path);
  SimulatedTimeLog timed(log);
  ClosedLoopOptions loop;
  loop.duration_s = duration_s;
  loop.on_message = timed.Tap();
  RunClosedLoop(*plant, *node, loop);
  timed.EndRun();
  log.Close();  // the log is written under a temporary name until then
  return path;
}

// The start model's values of the five, for the rig's true ones.
double Shipped(const std::string& name) {
  const auto plant = Plant::FromFile(kShipped);
  return ModelParameter(plant->model(), name, kShipped);
}

class SyntheticRigTest : public ::testing::TestWithParam<Rig> {};

TEST_P(SyntheticRigTest, ACloseLoopExcitationLogGivesTheRigsParameters) {
  const Rig& rig = GetParam();
  test::TempDir dir;
  // 0.1 .. 10 Hz, 2 V peak on top of the PI, 20 s: on 10 s records F_c came out 6 % and 16 % off
  // (its interval +-3 % and +-11 %), too few slips at each velocity to pin the friction.
  MultisineOptions fit_signal;
  fit_signal.duration_s = 20;
  fit_signal.f_low_hz = 0.1;
  fit_signal.f_high_hz = 10;
  fit_signal.amplitude_v = 2;
  fit_signal.crest_factor = 1.5;
  const std::string fit_log = LogExperiment(
      dir, "fit.lcm", rig, WriteExcitation(dir, "fit.csv", MakeMultisine(fit_signal).signal), 20);
  PrbsOptions validation_signal;  // another signal: a PRBS of 50 ms bits
  validation_signal.duration_s = 5;
  validation_signal.clock_s = 0.05;
  validation_signal.amplitude_v = 1.5;
  validation_signal.seed = rig.sensor_seed;
  const std::string validation_log =
      LogExperiment(dir, "validation.lcm", rig,
                    WriteExcitation(dir, "validation.csv", MakePrbs(validation_signal)), 5);

  const Record record = ReadRecord(fit_log);
  ASSERT_EQ(record.size(), 4000u);
  ASSERT_DOUBLE_EQ(record.period_s, 0.005);
  FitOptions options;
  options.names = {"flow_gain", "bulk_modulus", "f_coulomb", "sigma2", "mass"};
  const FitResult fit = FitModel(kShipped, record, options);
  const double truth[] = {rig.flow_gain, rig.bulk_modulus, rig.f_coulomb, rig.sigma2, rig.mass};
  const double tolerance[] = {0.03, 0.03, 0.10, 0.10, 0.05};  // the issue's
  for (int i = 0; i < 5; ++i) {
    const FittedParameter& p = fit.parameters[i];
    const double true_value = truth[i] * Shipped(p.name);
    EXPECT_NEAR(p.value / true_value, 1.0, tolerance[i])
        << p.name << ": fitted " << p.value << ", true " << true_value << ", start " << p.start;
    EXPECT_TRUE(p.identifiable()) << p.name << " +- " << 1.96 * p.std_error;
    // The interval says how well: the truth lies within a few of its standard errors.
    EXPECT_LT(std::abs(p.value - true_value), 2 * tolerance[i] * true_value);
  }
  // On the second record the fitted model does as well as the true one, within 1.2x.
  const Record validation = ReadRecord(validation_log);
  PlantOverrides fitted, true_values;
  for (int i = 0; i < 5; ++i) {
    const FittedParameter& p = fit.parameters[i];
    fitted.push_back({p.name, ParameterOverride::Kind::kValue, p.value});
    true_values.push_back({p.name, ParameterOverride::Kind::kValue, truth[i] * Shipped(p.name)});
  }
  const std::vector<double> nrmse_fit =
      Nrmse(validation, ReplayRecord(kShipped, fitted, validation));
  const std::vector<double> nrmse_true =
      Nrmse(validation, ReplayRecord(kShipped, true_values, validation));
  const std::vector<double> nrmse_start = Nrmse(validation, ReplayRecord(kShipped, {}, validation));
  for (int s = 0; s < 3; ++s) {
    EXPECT_LE(nrmse_fit[s], 1.2 * nrmse_true[s])
        << kFittedSignals[s] << ": fitted " << nrmse_fit[s] << ", true " << nrmse_true[s];
    EXPECT_GT(nrmse_start[s], 5 * nrmse_true[s]) << "the rig differs visibly from the start";
  }
  std::printf(
      "rig %s: %d iterations, %d replays, %.1f s; validation NRMSE y %.3g (true %.3g), "
      "p_a %.3g (%.3g), p_b %.3g (%.3g)\n",
      rig.name, fit.iterations, fit.replays, fit.seconds, nrmse_fit[0], nrmse_true[0], nrmse_fit[1],
      nrmse_true[1], nrmse_fit[2], nrmse_true[2]);
  for (const FittedParameter& p : fit.parameters) {
    std::printf("  %-12s fitted/true - 1 = %+.2e  (95 %% +- %.2e relative)\n", p.name.c_str(),
                p.value / (Shipped(p.name) * truth[&p - &fit.parameters[0]]) - 1,
                1.96 * p.std_error / p.value);
  }
}

INSTANTIATE_TEST_SUITE_P(ThreeRigs, SyntheticRigTest,
                         ::testing::Values(Rig{"heavier", 1.15, 0.8, 1.3, 0.76, 1.22, 11},
                                           Rig{"lighter", 0.85, 1.3, 0.7, 1.25, 0.8, 12},
                                           Rig{"stiffer", 1.25, 1.2, 1.4, 1.3, 1.3, 13}),
                         [](const auto& info) { return std::string(info.param.name); });

// A parameter the record holds nothing of: the orifice's laminar-turbulent transition pressure
// p_tr (1 bar) matters only while a land's pressure drop is below it, which this record, the
// supply at 100 bar and the chambers near 50, never shows. The fit must say so (an interval wider
// than the value, "identifiable" false, the parameter named "**no**" in the report) rather than
// return a confident number. Through the program, as a user runs it, with the report's files.
TEST(IdentificationTest, AParameterTheRecordDoesNotDetermineIsReportedAsSuch) {
  const Rig rig{"nominal", 1, 1, 1, 1, 1, 21};
  test::TempDir dir;
  MultisineOptions signal;
  signal.duration_s = 4;
  signal.f_low_hz = 0.5;
  signal.f_high_hz = 10;
  signal.amplitude_v = 2;
  const std::string log = LogExperiment(
      dir, "fit.lcm", rig, WriteExcitation(dir, "fit.csv", MakeMultisine(signal).signal), 4);
  const std::string report_dir = dir.Path("report");
  const test::ProgramResult run = test::RunToEnd(
      test::BinPath("nhms-identify"),
      {log, "--model", kShipped, "--fit", "transition_pressure,flow_gain", "--max-iterations", "5",
       "--report", report_dir, "-o", dir.Path("fitted.xml")},
      {}, std::chrono::seconds(120));
  ASSERT_EQ(run.exit_code(), 0) << run.err;
  std::ifstream json_file(report_dir + "/report.json");
  const nlohmann::json report = nlohmann::json::parse(json_file);
  const nlohmann::json& p_tr = report["parameters"][0];
  EXPECT_EQ(p_tr["name"], "transition_pressure");
  EXPECT_FALSE(p_tr["identifiable"].get<bool>()) << report.dump();
  const double half_width =
      p_tr["std_error"].is_null() ? INFINITY : 1.96 * p_tr["std_error"].get<double>();
  EXPECT_GT(half_width, 0.5 * p_tr["value"].get<double>()) << report.dump();
  // The other one, seen by every sample, is found (the rig is the start model) and confident.
  const nlohmann::json& k_v = report["parameters"][1];
  EXPECT_TRUE(k_v["identifiable"].get<bool>());
  EXPECT_NEAR(k_v["value"].get<double>() / 3.56e-7, 1.0, 0.01);
  EXPECT_NE(run.out.find("| transition_pressure |"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("| **no** |"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("iteration"), std::string::npos) << "progress on the terminal";
  // The fitted model loads, with the fitted value in place.
  const auto fitted = Plant::FromFile(dir.Path("fitted.xml"));
  EXPECT_NEAR(fitted->parameters().flow_gain / k_v["value"].get<double>(), 1.0, 1e-8);
  EXPECT_TRUE(std::ifstream(report_dir + "/signals.csv").good());
}

}  // namespace
}  // namespace nhms
