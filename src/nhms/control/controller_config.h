#pragma once
// Everything a controller is built from, read from YAML (config/controllers.yaml). Strict:
// every key is required, unknown keys are refused, values are checked for type, finiteness
// and range; any problem is one InputError line naming the file and the key. The exception: a
// controller's own section (casc, pi, bs2, or one of a controller added from outside,
// controller_registry.h) may be left out of a file that is not used to build that controller.

#include <map>
#include <string>

#include <yaml-cpp/yaml.h>

#include "nhms/control/backstepping_controller.h"
#include "nhms/control/config_section.h"
#include "nhms/control/full_backstepping_controller.h"
#include "nhms/control/load_mass_estimator.h"
#include "nhms/control/load_model.h"
#include "nhms/control/pi_position_controller.h"
#include "nhms/control/pressure_loop_gain_estimator.h"
#include "nhms/control/pressure_pid.h"
#include "nhms/control/valve_flow_inverse.h"

namespace nhms {

// The range control_period must lie in, s.
inline constexpr double kMinControlPeriodS = 1e-4;
inline constexpr double kMaxControlPeriodS = 0.1;
// Where the setpoint scenario accepts targets: |target| <= stroke - margin (docs/control.md
// "Setpoints"). nhms-ctrl does not load the model, so the stroke is the config's; where the model
// is loaded too (nhms-run --scenario setpoint) the stroke must lie within the model's
// (CheckSetpointStroke).
struct SetpointRange {
  double stroke = 0;                                // m, half-width of the joint range
  double margin = 0;                                // m, kept clear of each end stop
  double limit() const { return stroke - margin; }  // m, largest |target| accepted
};

// casc-ff: its own error gains and PID (the adaptation is casc's); the feed-forward inverts the
// config's nominal hydraulics (docs/control.md "casc-ff").
struct FeedforwardCascadeSettings {
  BacksteppingGains backstepping;            // l1, l2 its own; adaptation gains copied from casc's
  PressurePidGains pid;                      // no velocity feed-forward; u_max the nominal valve's
  double feedforward_lead = 0;               // s, u_ff asks for the flow needed this long ahead
  LoadMassEstimatorSettings mass_estimator;  // for backstepping.heavy_load
};

struct ControllerConfig {
  std::string source;        // where it was read from, for messages
  double period = 0;         // control period T, s
  double bessel_cutoff = 0;  // trajectory initialisation, rad/s
  LoadModel nominal;         // what the designer knows of the plant (docs/model.md defaults)
  // ... and of its valve and chambers (nominal_hydraulics; area from nominal_plant): the one
  // owner of u_max, K_v, p_S, V0, beta, C_l for every controller.
  HydraulicDesign hydraulics;
  SpoolDesign spool;
  ModelErrorFactors model_error;   // the controller's model = model_error.Apply(nominal)
  BacksteppingGains backstepping;  // adaptation gains in SI, from the normalised ones read
  EstimateBounds estimate_bounds;  // SI, from the factors of the prior read
  PressurePidGains pressure_pid;   // u_max from hydraulics; k_v derived (velocity_feedforward.h)
  PressureGainEstimatorSettings pressure_gain_estimator;  // casc's, normalises its PID
  PidNormalisation pid_normalisation;                     // ... this way
  PiGains pi;                                             // u_max from hydraulics
  SetpointRange setpoint;
  FullBacksteppingSettings bs2;  // its own period; valve, chambers and spool from above
  // Every controller section the file has, by its key; the built-in ones are also read into
  // the fields above.
  std::map<std::string, YAML::Node> sections;
  FeedforwardCascadeSettings casc_ff;

  LoadModel DesignModel() const { return model_error.Apply(nominal); }
  // The control period a controller runs at: its spec's (bs2's own), else control_period.
  // Throws InputError for an unknown name.
  double PeriodOf(const std::string& controller) const;
  // The key PeriodOf reads, for messages: "bs2.control_period" (its section's), else
  // "control_period".
  std::string PeriodKeyOf(const std::string& controller) const;
  // InputError naming the file, the key and `controller` if the file has no section `key`.
  void RequireSection(const std::string& key, const std::string& controller) const;
  // A strict reader of section `key` (RequireSection first), for a controller added from outside.
  ConfigSection Section(const std::string& key) const;
};

// Parses YAML text; `source` names it in messages (a file path, or "<test>").
ControllerConfig ParseControllerConfig(const std::string& yaml_text, const std::string& source);
// The two halves: the YAML tree of the text (InputError naming the place when it is malformed or
// empty), and the config read from a tree.
YAML::Node LoadControllerConfigYaml(const std::string& yaml_text, const std::string& source);
ControllerConfig ReadControllerConfig(const YAML::Node& root, const std::string& source);

// InputError unless the config's setpoint stroke lies within the model's joint range
// (model_stroke_m: its half-width; model_source names the model in the message).
void CheckSetpointStroke(const ControllerConfig& config, double model_stroke_m,
                         const std::string& model_source);

// InputError naming both files unless the config's u_max is the model's. Each side has one owner:
// the controllers clamp to the config's nominal valve, the sim's command gate refuses commands
// beyond the model's valve; a mismatch would run in process and fail over LCM.
void CheckValveRange(const ControllerConfig& config, double model_u_max_v,
                     const std::string& model_source);

// Reads and parses a file; InputError if it cannot be read.
ControllerConfig LoadControllerConfig(const std::string& path);

// config/controllers.yaml relative to the working directory if it exists there, else under the
// source tree this library was built from.
std::string DefaultControllerConfigPath();

}  // namespace nhms
