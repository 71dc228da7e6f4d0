#include "nhms/control/controller_config.h"

#include <cmath>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "nhms/control/controller_registry.h"
#include "nhms/core/errors.h"

#include "support/read_file.h"

namespace nhms {
namespace {

const std::string kShippedConfig = std::string(NHMS_SOURCE_DIR) + "/config/controllers.yaml";

using test::ReadFile;

// The shipped config with one line replaced (the first line that matches `pattern`).
std::string Edited(const std::string& pattern, const std::string& replacement) {
  const std::string text = ReadFile(kShippedConfig);
  const std::string out = std::regex_replace(text, std::regex(pattern), replacement,
                                             std::regex_constants::format_first_only);
  EXPECT_NE(out, text) << "pattern did not match: " << pattern;
  return out;
}

// Parses `text` and returns the one-line InputError message ("" if it parsed).
std::string ErrorOf(const std::string& text) {
  try {
    ParseControllerConfig(text, "cfg.yaml");
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.rfind("cfg.yaml", 0), 0u) << what;  // starts with the file
    return what;
  }
  return "";
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

TEST(ControllerConfig, ShippedConfigHasTheSeedValues) {
  const ControllerConfig c = LoadControllerConfig(kShippedConfig);
  EXPECT_EQ(c.source, kShippedConfig);
  EXPECT_EQ(c.period, 0.005);
  EXPECT_EQ(c.bessel_cutoff, 150.0);
  EXPECT_EQ(c.nominal.mass, 41.0);
  EXPECT_EQ(c.nominal.area, 946e-6);
  EXPECT_EQ(c.nominal.stiffness, 65000.0);
  EXPECT_EQ(c.nominal.v_stribeck, 0.001);
  EXPECT_EQ(c.hydraulics.u_max, 10.0);
  EXPECT_EQ(c.hydraulics.area, c.nominal.area);
  EXPECT_EQ(c.pressure_pid.u_max, 10.0);
  EXPECT_EQ(c.pi.u_max, 10.0);
  const LoadModel d = c.DesignModel();
  EXPECT_DOUBLE_EQ(d.mass, 0.9 * 41);
  EXPECT_DOUBLE_EQ(d.area, 1.1 * 946e-6);
  EXPECT_DOUBLE_EQ(d.stiffness, 0.8 * 65000);
  EXPECT_DOUBLE_EQ(d.damping, 0.8 * 500);
  EXPECT_DOUBLE_EQ(d.sigma0, 0.8 * 5880);
  EXPECT_DOUBLE_EQ(d.sigma1, 1.2 * 108);
  EXPECT_DOUBLE_EQ(d.sigma2, 0.9 * 500);
  EXPECT_EQ(d.f_coulomb, 100.0);
  EXPECT_EQ(d.f_static, 200.0);
  // Normalised gains become the update laws' SI gains: g |prior| / (s_phi s_v).
  const BacksteppingEstimates prior = BacksteppingEstimates::Prior(d);
  const YAML::Node adaptation = YAML::LoadFile(kShippedConfig)["casc"]["adaptation"];
  const YAML::Node scales = adaptation["scales"], gains = adaptation["gains"];
  const double s_v = scales["velocity"].as<double>();
  EXPECT_DOUBLE_EQ(c.backstepping.gamma_rho, gains["rho"].as<double>() * prior.rho /
                                                 (scales["acceleration"].as<double>() * s_v));
  EXPECT_DOUBLE_EQ(c.backstepping.gamma_theta[0], gains["theta"][0].as<double>() *
                                                      std::fabs(prior.theta[0]) /
                                                      (scales["position"].as<double>() * s_v));
  EXPECT_DOUBLE_EQ(c.backstepping.gamma_beta1,
                   gains["beta1"].as<double>() * prior.beta1 / (s_v * s_v));
  // The bias starts at 0: its gain and box are relative to F_s*/M*, its regressor is 1.
  const double bias_scale = d.f_static / d.mass;
  EXPECT_DOUBLE_EQ(c.backstepping.gamma_bias, gains["bias"].as<double>() * bias_scale / s_v);
  const double bias_bound = adaptation["bounds"]["bias"].as<double>() * bias_scale;
  EXPECT_DOUBLE_EQ(c.estimate_bounds.bias.upper, bias_bound);
  EXPECT_DOUBLE_EQ(c.estimate_bounds.bias.lower, -bias_bound);
  EXPECT_EQ(c.estimate_bounds.bias_dead_zone, adaptation["bias_dead_zone"].as<double>());
  // Boxes are factors of the prior, ordered also for the negative theta.
  const YAML::Node rho_box = adaptation["bounds"]["rho"];
  EXPECT_DOUBLE_EQ(c.estimate_bounds.rho.lower, rho_box[0].as<double>() * prior.rho);
  EXPECT_DOUBLE_EQ(c.estimate_bounds.rho.upper, rho_box[1].as<double>() * prior.rho);
  EXPECT_LT(c.estimate_bounds.theta[0].lower, prior.theta[0]);
  EXPECT_GT(c.estimate_bounds.theta[0].upper, prior.theta[0]);
  EXPECT_LT(c.estimate_bounds.theta[0].upper, 0.0);
  EXPECT_DOUBLE_EQ(c.estimate_bounds.adaptation_stroke, 0.05 - 0.002);
}

// setpoint.margin is the one margin: the setpoints' range and where casc and bs2 stop adapting.
TEST(ControllerConfig, OneMarginKeepsSetpointsAndAdaptationOffTheEndStops) {
  const ControllerConfig c =
      ParseControllerConfig(Edited(R"(margin: 0\.002)", "margin: 0.005"), "cfg.yaml");
  EXPECT_DOUBLE_EQ(c.setpoint.limit(), 0.045);
  EXPECT_DOUBLE_EQ(c.estimate_bounds.adaptation_stroke, 0.045);
  EXPECT_DOUBLE_EQ(c.bs2.adaptation_stroke, 0.045);
  // The key of its own that casc's adaptation had is refused: an old config says so.
  EXPECT_CONTAINS(ErrorOf(Edited(R"((\n    bias_dead_zone: \S+))", "$1\n    end_stop_margin: 0")),
                  "end_stop_margin");
}

TEST(ControllerConfig, DefaultPathFindsTheShippedConfig) {
  const ControllerConfig c = LoadControllerConfig(DefaultControllerConfigPath());
  EXPECT_EQ(c.period, 0.005);
}

TEST(ControllerConfig, MissingKeyIsNamedWithItsPath) {
  const std::string e = ErrorOf(Edited(R"(\n    kp: [^\n]*)", ""));
  EXPECT_CONTAINS(e, "key 'casc.pid.kp' is missing");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\ncontrol_period: [^\n]*)", "")),
                  "key 'control_period' is missing");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n      bias: 4\n)", "\n")),
                  "key 'casc.adaptation.gains.bias' is missing");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n      bias: 1.5 )", "\n      bias: -1.5 ")),
                  "casc.adaptation.bounds.bias");
}

// A controller's section may be left out of a file that is not used to build it: the file
// loads, the other controllers build, and building that one names the key and the controller.
TEST(ControllerConfig, AControllersSectionIsNeededOnlyToBuildIt) {
  const std::string text = Edited(R"(\npi:\n  kp: [^\n]*\n  ki: [^\n]*)", "");
  ASSERT_EQ(ErrorOf(text), "");
  const ControllerConfig c = ParseControllerConfig(text, "cfg.yaml");
  EXPECT_EQ(MakeController("casc-lugre", c)->name(), "casc-lugre");
  EXPECT_EQ(MakeController("bs2", c)->name(), "bs2");
  try {
    MakeController("pi", c);
    ADD_FAILURE() << "pi built without its section";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "cfg.yaml: key 'pi' is missing (controller pi is built from it)");
  }
  // A section that is there is read strictly, used or not.
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n  ki: 3000[^\n]*)", "\n  ki: 3000\n  kd: 1")),
                  "key 'pi.kd' is not a known key");
}

// k_v is not a key: derived from A and the nominal valve, A u_max / (K_v sqrt(p_S / 2)) = 11.88
// V s/m to three figures, the 11.9 casc was tuned with; it follows the valve data it comes from.
TEST(ControllerConfig, TheVelocityFeedforwardFollowsTheNominalValve) {
  const ControllerConfig c = ParseControllerConfig(ReadFile(kShippedConfig), "<test>");
  const HydraulicDesign& h = c.hydraulics;
  const double exact = h.area * h.u_max / (h.flow_gain * std::sqrt(h.supply_pressure / 2));
  EXPECT_NEAR(exact, 11.88, 0.005);
  EXPECT_EQ(c.pressure_pid.velocity_feedforward, 11.9);
  const ControllerConfig double_flow =
      ParseControllerConfig(Edited(R"(\n  flow_gain: [^\n]*)", "\n  flow_gain: 7.12e-7"), "<test>");
  EXPECT_EQ(double_flow.pressure_pid.velocity_feedforward, 5.94);  // 5.942 to three figures
  const ControllerConfig quarter_supply = ParseControllerConfig(
      Edited(R"(\n  supply_pressure: [^\n]*)", "\n  supply_pressure: 25e5"), "<test>");
  EXPECT_EQ(quarter_supply.pressure_pid.velocity_feedforward, 23.8);  // 23.77
  EXPECT_EQ(c.casc_ff.pid.velocity_feedforward, 0.0);  // u_ff carries casc-ff's load flow
  EXPECT_CONTAINS(
      ErrorOf(Edited(R"(\n    derivative_filter: 0.0025  [^\n]*)",
                     "\n    derivative_filter: 0.0025\n    velocity_feedforward: 11.9")),
      "key 'casc.pid.velocity_feedforward' is not a known key");
}

// casc's pressure-gain estimator (pressure_loop_gain_estimator.h) and how its PID follows it.
TEST(ControllerConfig, ThePressureGainEstimatorIsReadStrictly) {
  const ControllerConfig c = LoadControllerConfig(kShippedConfig);
  const PressureGainEstimatorSettings& g = c.pressure_gain_estimator;
  EXPECT_EQ(g.filter_rate, 50.0);
  EXPECT_EQ(g.initial_covariance, 1e4);
  EXPECT_EQ(g.box.lower, 0.3);
  EXPECT_EQ(g.box.upper, 3.0);
  EXPECT_EQ(g.lag_box.upper, 0.02);
  EXPECT_EQ(c.pid_normalisation.raise_exponent, 0.5);
  EXPECT_EQ(c.pid_normalisation.lag_integral, 400.0);
  EXPECT_EQ(c.hydraulics.overlap, 0.02);
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    forgetting_time: [^\n]*)", "")),
                  "key 'casc.pressure_gain_estimator.forgetting_time' is missing");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n  overlap: [^\n]*)", "")),
                  "key 'nominal_hydraulics.overlap' is missing");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(lag_bounds: \[[^\]]*\])", "lag_bounds: [0.001, 0.02]")),
                  "key 'casc.pressure_gain_estimator.lag_bounds' must be [lower, upper] with "
                  "lower <= 0 <= upper");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    raise_exponent: [^\n]*)", "\n    raise_exponent: 2")),
                  "casc.pressure_gain_estimator.raise_exponent");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    filter_rate: [^\n]*)", "\n    filter_rate: 0")),
                  "casc.pressure_gain_estimator.filter_rate");
}

// What the cascades feed back once settled at rest (rest_hold.h): the settle time in whole
// periods, the difference velocity's share within [0, 1], the observer's rate >= 0.
TEST(ControllerConfig, TheRestEstimatesAreReadStrictly) {
  const ControllerConfig c = LoadControllerConfig(kShippedConfig);
  const RestHoldSettings& h = c.backstepping.rest_hold;
  EXPECT_EQ(h.settle_periods, 40);  // 0.2 s at 200 Hz
  EXPECT_EQ(h.difference_velocity, 1.0);
  EXPECT_EQ(h.pressure_observer_rate, 10.0);
  EXPECT_EQ(c.casc_ff.backstepping.rest_hold.settle_periods, 40);  // casc's
  EXPECT_CONTAINS(
      ErrorOf(Edited(R"(\n    difference_velocity: [^\n]*)", "\n    difference_velocity: 1.5")),
      "key 'casc.rest_hold.difference_velocity' must be >= 0 and <= 1 (got 1.5)");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    pressure_observer_rate: [^\n]*)",
                                 "\n    pressure_observer_rate: -1")),
                  "casc.rest_hold.pressure_observer_rate");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    settle_time: [^\n]*)", "")),
                  "key 'casc.rest_hold.settle_time' is missing");
}

// casc-ff's L2 on a heavy load and the mass estimate behind it (docs/control.md "A heavy load").
TEST(ControllerConfig, TheHeavyLoadScheduleIsReadStrictly) {
  const ControllerConfig c = LoadControllerConfig(kShippedConfig);
  ASSERT_TRUE(c.casc_ff.backstepping.heavy_load.has_value());
  EXPECT_EQ(c.casc_ff.backstepping.heavy_load->l2_heavy, 110.0);
  EXPECT_EQ(c.casc_ff.backstepping.heavy_load->mass_ratio_low, 1.5);
  EXPECT_EQ(c.casc_ff.mass_estimator.filter_rate, 30.0);
  EXPECT_FALSE(c.backstepping.heavy_load.has_value());  // casc's own: none
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    l2: 110 [^\n]*)", "\n    l2: 50")),
                  "key 'casc_ff.heavy_load.l2' must be >= 70");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(mass_ratio: \[1.5, 3.5\])", "mass_ratio: [3.5, 1.5]")),
                  "casc_ff.heavy_load.mass_ratio");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    filter_rate: 30 [^\n]*)", "\n    filter_rate: 500")),
                  "key 'casc_ff.heavy_load.filter_rate' must be > 0 and <= 100");
}

// L1's schedule on the estimated beta: optional per cascade, read strictly when there.
TEST(ControllerConfig, TheL1ScheduleIsOptionalAndReadStrictly) {
  const ControllerConfig c = LoadControllerConfig(kShippedConfig);
  ASSERT_TRUE(c.backstepping.l1_schedule.has_value());
  EXPECT_EQ(c.backstepping.l1_schedule->l1_low, 60.0);
  EXPECT_EQ(c.backstepping.l1_schedule->bulk_ratio_low, 0.6);
  EXPECT_EQ(c.backstepping.l1_schedule->bulk_ratio_high, 0.9);
  ASSERT_TRUE(c.casc_ff.backstepping.l1_schedule.has_value());
  EXPECT_EQ(c.casc_ff.backstepping.l1_schedule->l1_low, 70.0);
  EXPECT_EQ(c.casc_ff.backstepping.l1, 140.0);

  const std::string casc_schedule =
      R"(\n    l1_schedule:\n      l1_low: 60[^\n]*\n      bulk_ratio: [^\n]*)";
  EXPECT_FALSE(
      ParseControllerConfig(Edited(casc_schedule, ""), "cfg.yaml").backstepping.l1_schedule);
  EXPECT_CONTAINS(ErrorOf(Edited(R"(bulk_ratio: \[0.6, 0.9\])", "bulk_ratio: [0.9, 0.6]")),
                  "key 'casc.backstepping.l1_schedule.bulk_ratio' must be [low, high] with low "
                  "< high");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(l1_low: 60)", "l1_low: 120")),
                  "casc.backstepping.l1_schedule.l1_low");  // above l1 (100)
  EXPECT_CONTAINS(ErrorOf(Edited(R"(l1_low: 70)", "l1_low: 0")),
                  "casc_ff.backstepping.l1_schedule.l1_low");
}

TEST(ControllerConfig, UnknownKeyIsNamedWithItsLine) {
  const std::string e = ErrorOf(Edited(R"(\n    kd: )", "\n    kdd: 1\n    kd: "));
  EXPECT_CONTAINS(e, "key 'casc.pid.kdd' is not a known key");
  EXPECT_CONTAINS(e, "expected: kp, ki, kd, derivative_filter");
  EXPECT_CONTAINS(e, "(line ");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\npi:)", "\nbs3: {}\npi:")), "key 'bs3' is not a known key");
}

TEST(ControllerConfig, Bs2HasItsOwnPeriodAndTheStarredDesignModel) {
  const ControllerConfig c = ParseControllerConfig(ReadFile(kShippedConfig), "<test>");
  EXPECT_EQ(c.PeriodOf("casc-lugre"), c.period);
  EXPECT_EQ(c.PeriodOf("pi"), c.period);
  EXPECT_EQ(c.PeriodOf("bs2"), c.bs2.period);
  const ControllerConfig fast = ParseControllerConfig(
      Edited(R"(\n  control_period: [^\n]*)", "\n  control_period: 0.0005"), "<test>");
  EXPECT_EQ(fast.PeriodOf("bs2"), 0.0005);
  EXPECT_EQ(fast.period, c.period);
  const LoadModel m = c.DesignModel();
  EXPECT_DOUBLE_EQ(c.bs2.law.b, m.area / m.mass);
  EXPECT_DOUBLE_EQ(c.bs2.law.a, (m.damping + m.sigma2) / m.mass);
  EXPECT_DOUBLE_EQ(c.bs2.theta_prior, m.stiffness / m.mass);
  EXPECT_DOUBLE_EQ(c.bs2.law.u_max, c.hydraulics.u_max);
  EXPECT_EQ(c.bs2.law.k_v, c.hydraulics.flow_gain);
  EXPECT_EQ(c.bs2.law.omega, c.spool.omega);
  EXPECT_GT(c.bs2.law.c5, 0.0);
  EXPECT_TRUE(c.bs2.theta_box.Contains(c.bs2.theta_prior));
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    l5: [^\n]*)", "")), "key 'bs2.gains.l5' is missing");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n  control_period: [^\n]*)", "\n  control_period: 0")),
                  "key 'bs2.control_period' must be >= 0.0001");
  EXPECT_THROW(c.PeriodOf("bs3"), InputError);
}

TEST(ControllerConfig, WrongTypesAreRefused) {
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    kp: [^\n]*)", "\n    kp: fast")),
                  "key 'casc.pid.kp' must be a number (got 'fast')");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    kp: [^\n]*)", "\n    kp: [1, 2]")),
                  "key 'casc.pid.kp' must be a number");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    kp: [^\n]*)", "\n    kp: 1 V/bar")),
                  "key 'casc.pid.kp' must be a number (got '1 V/bar')");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(theta: \[[^\]]*\])", "theta: [50]")),
                  "key 'casc.adaptation.gains.theta' must be a list of 2 numbers");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(theta: \[[^\]]*\])", "theta: [50, x]")),
                  "key 'casc.adaptation.gains.theta[1]' must be a number (got 'x')");
  EXPECT_CONTAINS(
      ErrorOf(Edited(R"(rho: \[[^\]]*\])", "rho: [1.5, 2]")),
      "key 'casc.adaptation.bounds.rho' must be [lower, upper] with lower <= 1 <= upper");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\nmodel_error:)", "\nmodel_error: 3\nunused:")),
                  "key 'model_error' must be a mapping");
  EXPECT_CONTAINS(ErrorOf("- 1\n- 2\n"), "the top level must be a mapping");
}

TEST(ControllerConfig, NonFiniteValuesAreRefused) {
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n  mass: 41)", "\n  mass: .nan")),
                  "key 'nominal_plant.mass' must be finite");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    ki: [^\n]*)", "\n    ki: .inf")),
                  "key 'casc.pid.ki' must be finite");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n  kp: 400)", "\n  kp: -.inf")), "key 'pi.kp' must be finite");
}

TEST(ControllerConfig, OutOfRangeValuesAreRefused) {
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    kp: [^\n]*)", "\n    kp: -1e-6")),
                  "key 'casc.pid.kp' must be >= 0 (got -1e-06)");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    l1: \d+)", "\n    l1: 0")),
                  "key 'casc.backstepping.l1' must be > 0 (got 0)");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n  area: 1.1)", "\n  area: -1.1")),
                  "key 'model_error.area' must be > 0");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\ncontrol_period: [^\n]*)", "\ncontrol_period: 5")),
                  "key 'control_period' must be >= 0.0001 and <= 0.1 (got 5)");
  // Above the Nyquist frequency pi / T = 628 rad/s the filter cannot be sampled.
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\nbessel_cutoff: [^\n]*)", "\nbessel_cutoff: 1000")),
                  "key 'bessel_cutoff' must be > 0 and <= 628.3");
}

TEST(ControllerConfig, SetpointRangeIsTheStrokeLessItsMargin) {
  const ControllerConfig shipped = LoadControllerConfig(kShippedConfig);
  EXPECT_EQ(shipped.setpoint.stroke, 0.05);
  EXPECT_EQ(shipped.setpoint.margin, 0.002);
  EXPECT_DOUBLE_EQ(shipped.setpoint.limit(), 0.048);
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n  margin: [^\n]*)", "\n  margin: 0.05")),
                  "key 'setpoint.margin' must be less than setpoint.stroke");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n  stroke: [^\n]*)", "\n  stroke: 0")),
                  "key 'setpoint.stroke' must be > 0");
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\nsetpoint:)", "\nsetpoints:")), "key 'setpoint' is missing");
  // Where the model is loaded too, its stroke bounds the config's.
  EXPECT_NO_THROW(CheckSetpointStroke(shipped, 0.05, "models/nhms.xml"));
  try {
    CheckSetpointStroke(shipped, 0.03, "short.xml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(std::string(e.what()),
                    "key 'setpoint.stroke' (0.05 m) must not exceed the "
                    "stroke of short.xml (0.03 m)");
  }
}

TEST(ControllerConfig, DuplicateKeyIsRefused) {
  EXPECT_CONTAINS(ErrorOf(Edited(R"(\n    ki: )", "\n    kp: 2\n    ki: ")),
                  "key 'casc.pid.kp' appears twice");
}

TEST(ControllerConfig, MalformedAndTruncatedYamlGiveTheLine) {
  std::string e = ErrorOf(Edited(R"(\n    l2: 70)", "\n    l2: [70"));
  EXPECT_CONTAINS(e, "malformed YAML");
  EXPECT_TRUE(std::regex_search(e, std::regex(R"(^cfg\.yaml:\d+:\d+: malformed YAML)"))) << e;
  e = ErrorOf("casc:\n  pid:\n    kp: 1\n   ki: 2\n");
  EXPECT_CONTAINS(e, "cfg.yaml:4:");
  // Cut after a key: the key without its value is named.
  const std::string text = ReadFile(kShippedConfig);
  const std::string cut = text.substr(0, text.find("bias_dead_zone:") + 15);
  EXPECT_CONTAINS(ErrorOf(cut), "key 'casc.adaptation.bias_dead_zone' must be a number");
  // Cut in the middle of a key: YAML reads the stub as part of the line before it, and the
  // key is missing.
  EXPECT_CONTAINS(ErrorOf(text.substr(0, text.find("bias_dead_zone:") + 5)),
                  "key 'casc.adaptation.bias_dead_zone' is missing");
  EXPECT_CONTAINS(ErrorOf(""), "cfg.yaml: empty controller config");
  EXPECT_CONTAINS(ErrorOf("# only a comment\n"), "cfg.yaml: empty controller config");
}

TEST(ControllerConfig, UnreadableFileIsNamed) {
  try {
    LoadControllerConfig("/nonexistent/controllers.yaml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "/nonexistent/controllers.yaml: cannot open the controller config");
  }
}

TEST(MakeController, BuildsEachNamedController) {
  const ControllerConfig c = LoadControllerConfig(kShippedConfig);
  for (const std::string& name : ControllerNames()) {
    const auto controller = MakeController(name, c);
    EXPECT_EQ(controller->name(), name);
  }
  EXPECT_EQ(ControllerNames(),
            (std::vector<std::string>{"casc-lugre", "casc", "pi", "bs2", "casc-ff"}));
}

TEST(ControllerColour, EveryControllerHasAColourOfItsOwn) {
  // Issue 19, item 7: with --plot and every controller, casc and bs2 were both blue.
  std::set<std::string> colours;
  for (const std::string& name : ControllerNames()) {
    EXPECT_TRUE(colours.insert(ControllerColour(name)).second)
        << name << ": " << ControllerColour(name);
  }
  EXPECT_EQ(ControllerColour("casc-lugre"), "tab:red");  // the seed's: with friction compensation
  EXPECT_EQ(ControllerColour("casc"), "tab:blue");       // and without
  EXPECT_THROW(ControllerColour("nope"), InputError);
}

TEST(MakeController, UnknownNameIsNamedWithTheValidOnes) {
  const ControllerConfig c = LoadControllerConfig(kShippedConfig);
  try {
    MakeController("bs3", c);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown controller 'bs3' (valid: casc-lugre, casc, pi, bs2, casc-ff)");
  }
}

}  // namespace
}  // namespace nhms
