#include "nhms/control/controller_config.h"

#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "nhms/control/controller_registry.h"
#include "nhms/control/velocity_feedforward.h"
#include "nhms/core/errors.h"
#include "nhms/core/input_file.h"
#include "nhms/core/message_text.h"
#include "nhms/core/project_files.h"

namespace nhms {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr bool kInclusive = ConfigSection::kInclusive;
constexpr bool kExclusive = ConfigSection::kExclusive;
// s: the longest settle_time of rest_hold taken (a minute of standing still is not a hold).
constexpr double kMaxSettleTime = 60;
using MapReader = ConfigSection;

LoadModel ReadNominal(MapReader map) {
  LoadModel m;
  m.mass = map.Number("mass", 0, kExclusive);
  m.area = map.Number("area", 0, kExclusive);
  m.stiffness = map.Number("stiffness", 0, kInclusive);
  m.damping = map.Number("damping", 0, kInclusive);
  m.sigma0 = map.Number("sigma0", 0, kExclusive);
  m.sigma1 = map.Number("sigma1", 0, kInclusive);
  m.sigma2 = map.Number("sigma2", 0, kInclusive);
  m.f_coulomb = map.Number("f_coulomb", 0, kExclusive);
  m.f_static = map.Number("f_static", 0, kExclusive);
  m.v_stribeck = map.Number("v_stribeck", 0, kExclusive);
  map.Finish();
  return m;
}

// The valve and chambers the controllers are designed on; A is nominal_plant's.
HydraulicDesign ReadNominalHydraulics(MapReader map, double area, SpoolDesign* spool) {
  HydraulicDesign h;
  h.area = area;
  h.u_max = map.Number("u_max", 0, kExclusive);
  h.flow_gain = map.Number("flow_gain", 0, kExclusive);
  h.supply_pressure = map.Number("supply_pressure", 0, kExclusive);
  h.volume = map.Number("volume", 0, kExclusive);
  h.bulk_modulus = map.Number("bulk_modulus", 0, kExclusive);
  h.leakage = map.Number("leakage", 0, kInclusive);
  h.overlap = map.Number("overlap", 0, kInclusive, 1);
  spool->omega = map.Number("spool_omega", 0, kExclusive);
  spool->zeta = map.Number("spool_zeta", 0, kExclusive);
  map.Finish();
  return h;
}

ModelErrorFactors ReadFactors(MapReader map) {
  ModelErrorFactors f;
  f.mass = map.Number("mass", 0, kExclusive);
  f.area = map.Number("area", 0, kExclusive);
  f.stiffness = map.Number("stiffness", 0, kExclusive);
  f.damping = map.Number("damping", 0, kExclusive);
  f.sigma0 = map.Number("sigma0", 0, kExclusive);
  f.sigma1 = map.Number("sigma1", 0, kExclusive);
  f.sigma2 = map.Number("sigma2", 0, kExclusive);
  map.Finish();
  return f;
}

void ReadErrorGains(MapReader map, BacksteppingGains* g) {
  g->l1 = map.Number("l1", 0, kExclusive);
  g->l2 = map.Number("l2", 0, kExclusive);
  g->l1_schedule.reset();
  if (map.Has("l1_schedule")) {
    MapReader schedule = map.Map("l1_schedule");
    PositionGainSchedule s;
    s.l1_low = schedule.Number("l1_low", 0, kExclusive, g->l1);
    const std::array<double, 2> ratio = schedule.IncreasingPair("bulk_ratio", 0, kExclusive);
    s.bulk_ratio_low = ratio[0];
    s.bulk_ratio_high = ratio[1];
    schedule.Finish();
    g->l1_schedule = s;
  }
  map.Finish();
}

// The scales that make the update laws' regressors and the error z2 dimensionless.
struct AdaptationScales {
  double position = 0, velocity = 0, acceleration = 0, bristle = 0;  // m, m/s, m/s^2, m
};

// The adaptation section: gains normalised, boxes as factors of the prior. `adaptation_stroke`:
// |y| beyond which the estimates hold, the setpoint range's limit (one margin for both).
// A normalised gain g (1/s) is the relative rate of change of an estimate while its regressor
// and z2 are at their scales: d(theta / |theta_0|)/dt = g (phi / s_phi) (z2 / s_v), so the SI
// gain of the update law is g |theta_0| / (s_phi s_v). casc's and bs2's adaptations both.
double SiAdaptationGain(double normalised, double prior, double regressor_scale,
                        double velocity_scale) {
  return normalised * std::fabs(prior) / (regressor_scale * velocity_scale);
}

// The bias F_bias/M has no prior (it starts at 0): its scale is F_s*/M*, the static friction's
// acceleration, and its gain and box are relative to that.
void ReadAdaptation(MapReader map, const LoadModel& design, double adaptation_stroke,
                    BacksteppingGains* g, EstimateBounds* bounds) {
  const BacksteppingEstimates prior = BacksteppingEstimates::Prior(design);
  const double bias_scale = design.f_static / design.mass;
  MapReader scales_map = map.Map("scales");
  AdaptationScales s;
  s.position = scales_map.Number("position", 0, kExclusive);
  s.velocity = scales_map.Number("velocity", 0, kExclusive);
  s.acceleration = scales_map.Number("acceleration", 0, kExclusive);
  s.bristle = scales_map.Number("bristle", 0, kExclusive);
  scales_map.Finish();

  MapReader gains = map.Map("gains");
  const std::array<double, 2> theta = gains.Pair("theta", 0, kInclusive);
  const auto si = [&](double normalised, double estimate, double regressor_scale) {
    const double gain = SiAdaptationGain(normalised, estimate, regressor_scale, s.velocity);
    if (!std::isfinite(gain)) {
      gains.Fail("key 'casc.adaptation.gains'",
                 "with these scales gives an update-law gain "
                 "that is not a finite number",
                 map.Node());
    }
    return gain;
  };
  g->gamma_theta = {si(theta[0], prior.theta[0], s.position),
                    si(theta[1], prior.theta[1], s.velocity)};
  g->gamma_rho = si(gains.Number("rho", 0, kInclusive), prior.rho, s.acceleration);
  g->gamma_beta0 = si(gains.Number("beta0", 0, kInclusive), prior.beta0, s.bristle);
  g->gamma_beta1 = si(gains.Number("beta1", 0, kInclusive), prior.beta1, s.velocity);
  g->gamma_bias = si(gains.Number("bias", 0, kInclusive), bias_scale, 1.0);
  gains.Finish();

  MapReader box = map.Map("bounds");
  const auto interval = [&](const std::string& key, double estimate) {
    const std::array<double, 2> f = box.FactorBox(key);
    const double a = f[0] * estimate, b = f[1] * estimate;
    return Interval{std::fmin(a, b), std::fmax(a, b)};
  };
  bounds->theta[0] = interval("theta_stiffness", prior.theta[0]);
  bounds->theta[1] = interval("theta_damping", prior.theta[1]);
  bounds->rho = interval("rho", prior.rho);
  bounds->beta0 = interval("beta0", prior.beta0);
  bounds->beta1 = interval("beta1", prior.beta1);
  const double bias_bound = bias_scale * box.Number("bias", 0, kInclusive);
  bounds->bias = Interval{-bias_bound, bias_bound};
  box.Finish();

  bounds->adaptation_stroke = adaptation_stroke;
  bounds->bias_dead_zone = map.Number("bias_dead_zone", 0, kInclusive, adaptation_stroke);
  map.Finish();
}

// The cascades' hold at rest (rest_hold.h); the overlap's step is the valve's overlap in volts.
RestHoldSettings ReadRestHold(MapReader map, double stroke, const HydraulicDesign& hydraulics,
                              double period) {
  RestHoldSettings h;
  h.zone = map.Number("zone", 0, kInclusive, stroke);
  h.release = map.Number("release", h.zone, kInclusive, stroke);
  h.reference_rate = map.Number("reference_rate", 0, kInclusive);
  h.approach = map.Number("approach", 0, kInclusive, stroke);
  h.integral_share = map.Number("integral_share", 0, kInclusive, 1);
  h.overlap_blend = map.Number("overlap_blend", 0, kInclusive);
  // In whole periods, to the nearest: 0.2 s / 0.005 s is 40 whatever its last bit.
  h.settle_periods = static_cast<int>(
      std::lround(map.Number("settle_time", 0, kInclusive, kMaxSettleTime) / period));
  h.difference_velocity = map.Number("difference_velocity", 0, kInclusive, 1);
  h.pressure_observer_rate = map.Number("pressure_observer_rate", 0, kInclusive);
  h.overlap_step = hydraulics.overlap * hydraulics.u_max;
  map.Finish();
  return h;
}

// The PID's gains; the feed-forward it adds and its clamp are the caller's to set.
PressurePidGains ReadPressurePid(MapReader map, double u_max) {
  PressurePidGains g;
  g.kp = map.Number("kp", 0, kInclusive);
  g.ki = map.Number("ki", 0, kInclusive);
  g.kd = map.Number("kd", 0, kInclusive);
  g.derivative_filter = map.Number("derivative_filter", 0, kInclusive);
  g.u_max = u_max;
  map.Finish();
  return g;
}

// The gain estimator of casc's inner loop (pressure_loop_gain_estimator.h).
PressureGainEstimatorSettings ReadPressureGainEstimator(MapReader map,
                                                        PidNormalisation* normalisation) {
  PressureGainEstimatorSettings s;
  s.filter_rate = map.Number("filter_rate", 0, kExclusive);
  s.forgetting_time = map.Number("forgetting_time", 0, kExclusive);
  s.initial_covariance = map.Number("initial_covariance", 0, kInclusive);
  const std::array<double, 2> box = map.FactorBox("bounds");
  s.box = Interval{box[0], box[1]};
  const std::array<double, 2> lag =  // s
      map.Pair("lag_bounds", -std::numeric_limits<double>::infinity(), kExclusive);
  if (!(lag[0] <= 0 && 0 <= lag[1])) {
    map.Fail("key 'casc.pressure_gain_estimator.lag_bounds'",
             "must be [lower, upper] with lower <= 0 <= upper", map.Node()["lag_bounds"]);
  }
  s.lag_box = Interval{lag[0], lag[1]};
  normalisation->raise_exponent = map.Number("raise_exponent", 0, kInclusive, 1);
  normalisation->lag_proportional = map.Number("lag_proportional", 0, kInclusive);
  normalisation->lag_integral = map.Number("lag_integral", 0, kInclusive);
  s.min_opening = map.Number("min_opening", 0, kInclusive, 1);
  map.Finish();
  return s;
}

// casc-ff: error gains and PID; the adaptation is casc's (`casc_adaptation`). Its PID has no
// velocity feed-forward: u_ff carries the load flow.
FeedforwardCascadeSettings ReadFeedforwardCascade(MapReader map,
                                                  const BacksteppingGains& casc_adaptation,
                                                  double u_max, double period) {
  FeedforwardCascadeSettings s;
  s.backstepping = casc_adaptation;
  ReadErrorGains(map.Map("backstepping"), &s.backstepping);
  s.pid = ReadPressurePid(map.Map("pid"), u_max);
  s.feedforward_lead = map.Number("feedforward_lead", 0, kInclusive);
  MapReader heavy = map.Map("heavy_load");
  HeavyLoadSchedule h;
  h.l2_heavy = heavy.Number("l2", s.backstepping.l2, kInclusive);
  const std::array<double, 2> ratio = heavy.IncreasingPair("mass_ratio", 0, kExclusive);
  h.mass_ratio_low = ratio[0];
  h.mass_ratio_high = ratio[1];
  // The filter is Euler-stepped at the control period: lambda T up to a half.
  s.mass_estimator.filter_rate = heavy.Number("filter_rate", 0, kExclusive, 0.5 / period);
  s.mass_estimator.forgetting_time = heavy.Number("forgetting_time", 0, kExclusive);
  heavy.Finish();
  s.backstepping.heavy_load = h;
  map.Finish();
  return s;
}

PiGains ReadPi(MapReader map) {
  PiGains g;
  g.kp = map.Number("kp", 0, kInclusive);
  g.ki = map.Number("ki", 0, kInclusive);
  map.Finish();
  return g;
}

SetpointRange ReadSetpoint(MapReader map) {
  SetpointRange r;
  r.stroke = map.Number("stroke", 0, kExclusive);
  r.margin = map.Number("margin", 0, kInclusive);
  if (r.margin >= r.stroke) {
    std::ostringstream got;
    got << " (got " << r.margin << " against stroke " << r.stroke << ")";
    map.Fail("key 'setpoint.margin'", "must be less than setpoint.stroke" + got.str(), {});
  }
  map.Finish();
  return r;
}

// bs2: its period, the smooth sign's width, gains and the adaptation of theta = k/M
// (normalised gain as CASC's, box as factors of k*/M*); valve, chambers and spool are the
// config's nominal ones.
FullBacksteppingSettings ReadFullBackstepping(MapReader map, const LoadModel& design,
                                              const HydraulicDesign& hydraulics,
                                              const SpoolDesign& spool, double adaptation_stroke) {
  FullBacksteppingSettings s;
  s.period = map.Number("control_period", kMinControlPeriodS, kInclusive, kMaxControlPeriodS);
  FullBacksteppingParameters& p = s.law;
  p.c_l = hydraulics.leakage;
  p.k_v = hydraulics.flow_gain;
  p.p_s = hydraulics.supply_pressure;
  p.omega = spool.omega;
  p.zeta = spool.zeta;
  p.eps = map.Number("sign_width", 0, kExclusive);
  MapReader gains = map.Map("gains");
  p.l1 = gains.Number("l1", 0, kExclusive);
  p.l2 = gains.Number("l2", 0, kExclusive);
  p.l3 = gains.Number("l3", 0, kExclusive);
  p.l4 = gains.Number("l4", 0, kExclusive);
  p.l5 = gains.Number("l5", 0, kExclusive);
  const double weight_rate = gains.Number("lyapunov_rate", 0, kExclusive);
  gains.Finish();
  MapReader adaptation = map.Map("adaptation");
  s.theta_prior = design.stiffness / design.mass;
  const double position = adaptation.Number("position_scale", 0, kExclusive);
  const double velocity = adaptation.Number("velocity_scale", 0, kExclusive);
  p.gamma = SiAdaptationGain(adaptation.Number("theta", 0, kInclusive), s.theta_prior, position,
                             velocity);
  const std::array<double, 2> box = adaptation.FactorBox("theta_bounds");
  s.theta_box = Interval{box[0] * s.theta_prior, box[1] * s.theta_prior};
  s.adaptation_stroke = adaptation_stroke;
  adaptation.Finish();
  map.Finish();

  p.a = (design.damping + design.sigma2) / design.mass;
  p.b = design.area / design.mass;
  p.area = design.area;
  p.h = 2 * hydraulics.bulk_modulus / hydraulics.volume;
  p.u_max = hydraulics.u_max;
  // Each weight takes the next error to the units of the one before, over weight_rate (1/s):
  // b z3 is an acceleration, b z3 / weight_rate a velocity like z2 (docs/bs2.md).
  const double flow_scale = p.k_v * std::sqrt(p.p_s / 2);  // dQ/dx_v at p_L = 0, m^3/s
  const double per_rate = 1 / (weight_rate * weight_rate);
  p.c3 = p.b * p.b * per_rate;
  p.c4 = p.c3 * p.h * p.h * per_rate;
  p.c5 = p.c4 * flow_scale * flow_scale * per_rate;
  return s;
}

}  // namespace

double ControllerConfig::PeriodOf(const std::string& controller) const {
  const ControllerSpec& spec = FindController(controller);
  return spec.period ? spec.period(*this) : period;
}

std::string ControllerConfig::PeriodKeyOf(const std::string& controller) const {
  const ControllerSpec& spec = FindController(controller);
  return spec.period ? spec.config_section + ".control_period" : "control_period";
}

void ControllerConfig::RequireSection(const std::string& key, const std::string& controller) const {
  if (sections.count(key)) return;
  throw InputError(source + ": key '" + key + "' is missing (controller " + controller +
                   " is built from it)");
}

ConfigSection ControllerConfig::Section(const std::string& key) const {
  const auto it = sections.find(key);
  if (it == sections.end()) throw InputError(source + ": key '" + key + "' is missing");
  return ConfigSection(it->second, key, source);
}

YAML::Node LoadControllerConfigYaml(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    std::ostringstream what;
    what << source << ":" << e.mark.line + 1 << ":" << e.mark.column + 1
         << ": malformed YAML: " << e.msg;
    throw InputError(Printable(what.str()));
  }
  if (root.IsNull()) throw InputError(source + ": empty controller config");
  return root;
}

ControllerConfig ParseControllerConfig(const std::string& yaml_text, const std::string& source) {
  return ReadControllerConfig(LoadControllerConfigYaml(yaml_text, source), source);
}

ControllerConfig ReadControllerConfig(const YAML::Node& root, const std::string& source) {
  ControllerConfig c;
  c.source = source;
  MapReader top(root, "", source);
  // 0.1 ms to 100 ms: beyond either end the period is a unit slip (1e-9 would be 10^9 periods a
  // simulated second), not a controller's rate. Whether it is a whole number of the model's
  // timesteps is checked where the model is known (nhms-run).
  c.period = top.Number("control_period", kMinControlPeriodS, kInclusive, kMaxControlPeriodS);
  const double nyquist = kPi / c.period;
  c.bessel_cutoff = top.Number("bessel_cutoff", 0, kExclusive, nyquist);
  c.setpoint = ReadSetpoint(top.Map("setpoint"));
  c.nominal = ReadNominal(top.Map("nominal_plant"));
  c.hydraulics = ReadNominalHydraulics(top.Map("nominal_hydraulics"), c.nominal.area, &c.spool);
  c.model_error = ReadFactors(top.Map("model_error"));
  for (const std::string& key : ControllerConfigSections()) {
    if (!top.Has(key)) continue;
    c.sections[key] = root[key];
    if (key == "casc") {
      MapReader casc = top.Map("casc");
      ReadErrorGains(casc.Map("backstepping"), &c.backstepping);
      c.backstepping.rest_hold =
          ReadRestHold(casc.Map("rest_hold"), c.setpoint.stroke, c.hydraulics, c.period);
      ReadAdaptation(casc.Map("adaptation"), c.DesignModel(), c.setpoint.limit(), &c.backstepping,
                     &c.estimate_bounds);
      c.pressure_pid = ReadPressurePid(casc.Map("pid"), c.hydraulics.u_max);
      c.pressure_pid.velocity_feedforward = VelocityFeedforwardGain(c.hydraulics);
      c.pressure_gain_estimator =
          ReadPressureGainEstimator(casc.Map("pressure_gain_estimator"), &c.pid_normalisation);
      casc.Finish();
    } else if (key == "pi") {
      c.pi = ReadPi(top.Map("pi"));
    } else if (key == "bs2") {
      c.bs2 = ReadFullBackstepping(top.Map("bs2"), c.DesignModel(), c.hydraulics, c.spool,
                                   c.setpoint.limit());
    } else if (key == "casc_ff") {
      c.casc_ff =
          ReadFeedforwardCascade(top.Map("casc_ff"), c.backstepping, c.hydraulics.u_max, c.period);
    }
  }
  top.Finish();
  c.pi.u_max = c.hydraulics.u_max;
  return c;
}

void CheckSetpointStroke(const ControllerConfig& config, double model_stroke_m,
                         const std::string& model_source) {
  if (config.setpoint.stroke <= model_stroke_m) return;
  std::ostringstream what;
  what << config.source << ": key 'setpoint.stroke' (" << config.setpoint.stroke
       << " m) must not exceed the stroke of " << model_source << " (" << model_stroke_m << " m)";
  throw InputError(what.str());
}

void CheckValveRange(const ControllerConfig& config, double model_u_max_v,
                     const std::string& model_source) {
  if (config.hydraulics.u_max == model_u_max_v) return;
  throw InputError(config.source + ": key 'nominal_hydraulics.u_max' (" +
                   FormatNumber(config.hydraulics.u_max) + " V) must be the valve's u_max of " +
                   model_source + " (" + FormatNumber(model_u_max_v) + " V)");
}

ControllerConfig LoadControllerConfig(const std::string& path) {
  return ParseControllerConfig(ReadBoundedFile(path, "controller config (YAML)", kMaxYamlBytes),
                               path);
}

std::string DefaultControllerConfigPath() { return ProjectFile("config/controllers.yaml"); }

}  // namespace nhms
