#include "nhms/datasheet/datasheet.h"

#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "nhms/core/errors.h"
#include "nhms/core/input_file.h"
#include "nhms/datasheet/mjcf_writer.h"
#include "nhms/datasheet/units.h"

namespace nhms {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Documented defaults (docs/identification.md, "The datasheet"), each stated in the model's
// comment where it is used.
constexpr double kDefaultSpoolDamping = 0.7;  // a servo valve's spool, when the sheet gives none
constexpr double kDefaultTransitionPressure = 1e5;  // Pa, the laminar region of the orifice
// LuGre bristles from a Stribeck curve: the seed's presliding displacement F_s / sigma_0
// (200 N / 5880 N/m = 34 um) and its bristle damping ratio sigma_1 / (2 sqrt(sigma_0 M))
// (108 / (2 sqrt(5880 * 41)) = 0.11).
constexpr double kDefaultPreslidingDisplacement = 200.0 / 5880.0;  // m
constexpr double kDefaultBristleDampingRatio = 0.11;

std::string LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? std::to_string(mark.line + 1) : "?";
}

// One mapping of the datasheet, read strictly: every key read once, no unknown keys.
class Section {
 public:
  // `line`: where the section's key is (a missing figure is reported there).
  Section(const YAML::Node& node, std::string path, std::string source, std::string line)
      : node_(node), path_(std::move(path)), source_(std::move(source)), line_(std::move(line)) {
    if (!node_.IsMap()) Fail(node_, "must be a mapping of figures");
  }

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& problem) const {
    throw InputError(source_ + ":" + LineOf(at) + ": " + (path_.empty() ? "" : path_) + " " +
                     problem);
  }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  bool Has(const std::string& key) {
    known_.insert(key);
    return static_cast<bool>(node_[key]);
  }
  YAML::Node Get(const std::string& key) {
    known_.insert(key);
    const YAML::Node value = node_[key];
    if (!value) {
      throw InputError(source_ + ":" + line_ + ": " + Path(key) + " is missing");
    }
    return value;
  }
  Section Map(const std::string& key) {
    const YAML::Node value = Get(key);
    std::string line = LineOf(value);
    for (const auto& entry : node_) {
      if (entry.first.Scalar() == key) line = LineOf(entry.first);
    }
    return Section(value, Path(key), source_, line);
  }

  // A figure with its unit; `positive`: > 0, else >= 0. Records where it came from.
  double Quantity(const std::string& key, Dimension dimension, bool positive) {
    const YAML::Node value = Get(key);
    const std::string where = source_ + ":" + LineOf(value) + ": " + Path(key);
    if (!value.IsScalar()) throw InputError(where + " must be a number with a unit");
    const double x = ParseQuantity(value.Scalar(), dimension, where);
    if (positive ? !(x > 0) : !(x >= 0)) {
      throw InputError(where + " must be " + (positive ? "> 0" : ">= 0") + " (got '" +
                       value.Scalar() + "')");
    }
    return x;
  }
  // "rated_flow 40 L/min (line 14)": the figure as the sheet gives it, for a model's comment.
  std::string Figure(const std::string& key) const {
    const YAML::Node value = node_[key];
    return Path(key) + " " + value.Scalar() + " (line " + LineOf(value) + ")";
  }
  std::string Text(const std::string& key) {
    const YAML::Node value = Get(key);
    if (!value.IsScalar()) Fail(value, key + " must be a word");
    return value.Scalar();
  }
  const YAML::Node& node() const { return node_; }

  void Finish() const {
    for (const auto& entry : node_) {
      const std::string key = entry.first.Scalar();
      if (!known_.count(key)) {
        throw InputError(source_ + ":" + LineOf(entry.first) + ": " + Path(key) +
                         " is not a datasheet figure (docs/identification.md)");
      }
    }
  }

 private:
  YAML::Node node_;
  std::string path_;
  std::string source_;
  std::string line_;
  std::set<std::string> known_;
};

class CylinderReader {
 public:
  explicit CylinderReader(CylinderDatasheet& out) : out_(out) {}
  void Add(const std::string& name, double value, const std::string& origin) {
    out_.values.push_back({name, value, origin});
  }

  void Read(Section& top) {
    if (top.Has("mounting")) {
      const std::string mounting = top.Text("mounting");
      if (mounting != "horizontal" && mounting != "vertical") {
        top.Fail(top.node()["mounting"],
                 "mounting must be horizontal or vertical (got '" + mounting + "')");
      }
      out_.vertical = mounting == "vertical";
    }
    Section cylinder = top.Map("cylinder");
    Section valve = top.Map("valve");
    Section supply = top.Map("supply");
    Section oil = top.Map("oil");
    Section load = top.Map("load");
    Section friction = top.Map("friction");

    // Cylinder and chambers.
    const std::string rod = cylinder.Text("rod");
    double area = 0;
    std::string area_origin;
    if (rod == "single") {
      cylinder.Fail(cylinder.node()["rod"],
                    "rod single: the plant's cylinder has one area on both sides (docs/model.md); "
                    "a single-rod cylinder is not modelled");
    } else if (rod != "double") {
      cylinder.Fail(cylinder.node()["rod"], "rod must be double or single (got '" + rod + "')");
    }
    if (cylinder.Has("area")) {
      area = cylinder.Quantity("area", Dimension::kArea, true);
      area_origin = cylinder.Figure("area") + ", each side";
    } else {
      const double bore = cylinder.Quantity("bore", Dimension::kLength, true);
      const double rod_d = cylinder.Quantity("rod_diameter", Dimension::kLength, true);
      if (!(rod_d < bore)) {
        cylinder.Fail(cylinder.node()["rod_diameter"], "rod_diameter must be below the bore");
      }
      area = kPi / 4 * (bore * bore - rod_d * rod_d);
      area_origin = "pi/4 (D^2 - d^2), " + cylinder.Figure("bore") + ", " +
                    cylinder.Figure("rod_diameter") + ", each side (double rod)";
    }
    const double stroke = cylinder.Quantity("stroke", Dimension::kLength, true);
    const double volume_a = ChamberVolume(cylinder, "a", area, stroke);
    const std::string origin_a = chamber_origin_;
    const double volume_b = ChamberVolume(cylinder, "b", area, stroke);
    const std::string origin_b = chamber_origin_;
    cylinder.Finish();
    Add("area", area, area_origin);
    Add("volume_a0", volume_a, origin_a);
    Add("volume_b0", volume_b, origin_b);

    // Oil.
    const bool effective = oil.Has("effective_bulk_modulus");
    if (effective == oil.Has("bulk_modulus")) {
      oil.Fail(oil.node(),
               "needs one of bulk_modulus (the oil's) and effective_bulk_modulus "
               "(with hoses and entrained air)");
    }
    const std::string beta_key = effective ? "effective_bulk_modulus" : "bulk_modulus";
    const double beta = oil.Quantity(beta_key, Dimension::kPressure, true);
    Add("bulk_modulus", beta,
        oil.Figure(beta_key) +
            (effective ? ": effective, as given" : ": the oil's; hoses and air would lower it"));
    const double leakage = oil.Quantity("leakage", Dimension::kLeakage, false);
    Add("leakage", leakage, oil.Figure("leakage") + ": internal, across the piston");
    oil.Finish();

    // Valve.
    const double u_max = valve.Quantity("rated_voltage", Dimension::kVoltage, true);
    Add("u_max", u_max,
        valve.Figure("rated_voltage") + ": full opening, the input saturates there");
    double omega = 0;
    std::string omega_origin;
    if (valve.Has("bandwidth_90deg") == valve.Has("natural_frequency")) {
      valve.Fail(valve.node(),
                 "needs one of bandwidth_90deg (Hz at -90 degrees phase) and "
                 "natural_frequency (Hz)");
    }
    if (valve.Has("bandwidth_90deg")) {
      omega = 2 * kPi * valve.Quantity("bandwidth_90deg", Dimension::kFrequency, true);
      omega_origin = "2 pi f, " + valve.Figure("bandwidth_90deg") +
                     ": a second-order spool has -90 degrees at its natural frequency";
    } else {
      omega = 2 * kPi * valve.Quantity("natural_frequency", Dimension::kFrequency, true);
      omega_origin = "2 pi f, " + valve.Figure("natural_frequency");
    }
    Add("spool_omega", omega, omega_origin);
    if (valve.Has("damping")) {
      Add("spool_zeta", valve.Quantity("damping", Dimension::kDimensionless, true),
          valve.Figure("damping"));
    } else {
      Add("spool_zeta", kDefaultSpoolDamping, "default (the datasheet gives no spool damping)");
    }
    Add("overlap", valve.Quantity("overlap", Dimension::kRatio, false),
        valve.Figure("overlap") + " of the spool stroke");
    const double q_rated = valve.Quantity("rated_flow", Dimension::kFlow, true);
    const double dp_rated = valve.Quantity("rated_pressure_drop", Dimension::kPressure, true);
    Add("flow_gain", q_rated / std::sqrt(dp_rated),
        "Q / sqrt(dp), " + valve.Figure("rated_flow") + " at " +
            valve.Figure("rated_pressure_drop") + " per land");
    const double p_s = supply.Quantity("supply_pressure", Dimension::kPressure, true);
    Add("supply_pressure", p_s, supply.Figure("supply_pressure") + ", gauge");
    const double p_t = supply.Quantity("tank_pressure", Dimension::kPressure, false);
    if (!(p_t < p_s))
      supply.Fail(supply.node()["tank_pressure"], "tank_pressure must be below supply");
    Add("tank_pressure", p_t, supply.Figure("tank_pressure") + ", gauge");
    supply.Finish();
    if (valve.Has("transition_pressure")) {
      Add("transition_pressure", valve.Quantity("transition_pressure", Dimension::kPressure, true),
          valve.Figure("transition_pressure"));
    } else {
      Add("transition_pressure", kDefaultTransitionPressure,
          "default 1 bar (the orifice's laminar region; not on a datasheet)");
    }
    valve.Finish();

    // Load (read before the friction: the default bristle damping needs the mass).
    const double mass = load.Quantity("mass", Dimension::kMass, true);
    const double spring = load.Quantity("spring", Dimension::kStiffness, false);
    const double damping = load.Quantity("damping", Dimension::kDamping, false);
    const std::string mass_origin = load.Figure("mass");
    const std::string spring_origin = load.Figure("spring");
    const std::string damping_origin = load.Figure("damping");
    load.Finish();

    ReadFriction(friction, mass);
    if (top.Has("sensors")) {
      Section sensors = top.Map("sensors");
      ReadSensors(sensors);
    } else {
      ReadSensors(std::nullopt);
    }
    top.Finish();

    Add("mass", mass, mass_origin + ": moved by the piston, rod and piston included");
    Add("stiffness", spring, spring_origin);
    Add("damping", damping, damping_origin);
    Add("stroke", stroke / 2, "half of " + cylinder.Figure("stroke") + ": y = 0 at mid stroke");
  }

 private:
  // V_0 at mid stroke: the dead volume at the chamber's own end plus half the swept volume, plus
  // its hose, or the volume at mid stroke as given.
  double ChamberVolume(Section& cylinder, const std::string& side, double area, double stroke) {
    const std::string dead_key = "dead_volume_" + side;
    const std::string mid_key = "volume_" + side + "_at_mid_stroke";
    if (cylinder.Has(dead_key) == cylinder.Has(mid_key)) {
      cylinder.Fail(cylinder.node(), "needs one of " + dead_key + " and " + mid_key);
    }
    double volume = 0;
    if (cylinder.Has(mid_key)) {
      volume = cylinder.Quantity(mid_key, Dimension::kVolume, true);
      chamber_origin_ = cylinder.Figure(mid_key);
    } else {
      volume = cylinder.Quantity(dead_key, Dimension::kVolume, true) + area * stroke / 2;
      chamber_origin_ = cylinder.Figure(dead_key) + " + A stroke / 2";
    }
    const std::string length_key = "hose_" + side + "_length";
    const std::string diameter_key = "hose_" + side + "_inner_diameter";
    if (cylinder.Has(length_key) != cylinder.Has(diameter_key)) {
      cylinder.Fail(cylinder.node(), "a hose needs both " + length_key + " and " + diameter_key);
    }
    if (cylinder.Has(length_key)) {
      const double length = cylinder.Quantity(length_key, Dimension::kLength, true);
      const double d = cylinder.Quantity(diameter_key, Dimension::kLength, true);
      volume += kPi / 4 * d * d * length;
      chamber_origin_ +=
          " + pi/4 d^2 L, " + cylinder.Figure(length_key) + ", " + cylinder.Figure(diameter_key);
    }
    return volume;
  }

  void ReadFriction(Section& friction, double mass) {
    if (friction.Has("lugre") == friction.Has("stribeck")) {
      friction.Fail(friction.node(), "needs one of lugre and stribeck");
    }
    if (friction.Has("lugre")) {
      Section l = friction.Map("lugre");
      const double sigma0 = l.Quantity("sigma0", Dimension::kStiffness, true);
      Add("sigma0", sigma0, l.Figure("sigma0"));
      Add("sigma1", l.Quantity("sigma1", Dimension::kDamping, false), l.Figure("sigma1"));
      Add("sigma2", l.Quantity("sigma2", Dimension::kDamping, false), l.Figure("sigma2"));
      ReadCurve(l, "coulomb", "static", "stribeck_velocity");
      l.Finish();
    } else {
      Section s = friction.Map("stribeck");
      const double f_static = s.Quantity("static", Dimension::kForce, true);
      double sigma0 = 0;
      if (s.Has("bristle_stiffness")) {
        sigma0 = s.Quantity("bristle_stiffness", Dimension::kStiffness, true);
        Add("sigma0", sigma0, s.Figure("bristle_stiffness"));
      } else {
        sigma0 = f_static / kDefaultPreslidingDisplacement;
        Add("sigma0", sigma0,
            "default F_s / 34 um (the seed's presliding displacement), " + s.Figure("static"));
      }
      if (s.Has("bristle_damping")) {
        Add("sigma1", s.Quantity("bristle_damping", Dimension::kDamping, false),
            s.Figure("bristle_damping"));
      } else {
        Add("sigma1", kDefaultBristleDampingRatio * 2 * std::sqrt(sigma0 * mass),
            "default 0.11 * 2 sqrt(sigma0 M) (the seed's bristle damping ratio)");
      }
      Add("sigma2", s.Quantity("viscous", Dimension::kDamping, false), s.Figure("viscous"));
      ReadCurve(s, "coulomb", "static", "stribeck_velocity");
      s.Finish();
    }
    friction.Finish();
  }

  void ReadCurve(Section& s, const char* coulomb, const char* stat, const char* velocity) {
    const double f_c = s.Quantity(coulomb, Dimension::kForce, true);
    const double f_s = s.Quantity(stat, Dimension::kForce, true);
    if (f_s < f_c) s.Fail(s.node()[stat], std::string(stat) + " must be at least " + coulomb);
    Add("f_coulomb", f_c, s.Figure(coulomb));
    Add("f_static", f_s, s.Figure(stat));
    Add("v_stribeck", s.Quantity(velocity, Dimension::kVelocity, true), s.Figure(velocity));
  }

  void ReadSensors(std::optional<Section> sensors) {
    struct Figure {
      const char* key;
      const char* numeric;
      Dimension dimension;
    };
    const Figure figures[] = {
        {"position_noise", "sensor_position_std", Dimension::kLength},
        {"velocity_noise", "sensor_velocity_std", Dimension::kVelocity},
        {"pressure_noise", "sensor_pressure_std", Dimension::kPressure},
        {"position_quantum", "sensor_position_quantum", Dimension::kLength},
        {"velocity_quantum", "sensor_velocity_quantum", Dimension::kVelocity},
        {"pressure_quantum", "sensor_pressure_quantum", Dimension::kPressure},
    };
    for (const Figure& f : figures) {
      if (sensors && sensors->Has(f.key)) {
        Add(f.numeric, sensors->Quantity(f.key, f.dimension, false), sensors->Figure(f.key));
      } else {
        Add(f.numeric, 0, "ideal (not given)");
      }
    }
    if (sensors && sensors->Has("seed")) {
      const YAML::Node seed = sensors->Get("seed");
      double value = -1;
      try {
        value = seed.as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!(value >= 0 && value == std::floor(value) && value < 4294967296.0)) {
        sensors->Fail(seed, "seed must be a whole number");
      }
      Add("sensor_seed", value, sensors->Figure("seed"));
    } else {
      Add("sensor_seed", 1, "default");
    }
    if (sensors) sensors->Finish();
  }

  CylinderDatasheet& out_;
  std::string chamber_origin_;
};

}  // namespace

double CylinderDatasheet::Value(const std::string& name) const {
  for (const DerivedValue& v : values) {
    if (v.name == name) return v.value;
  }
  throw std::logic_error("datasheet value " + name + " was never derived");
}

Datasheet ReadDatasheet(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(ReadBoundedFile(path, "datasheet", kMaxYamlBytes));
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": not YAML: " + e.msg);
  }
  if (!root || !root.IsMap()) throw InputError(path + ": a datasheet is a YAML mapping");
  Section top(root, "", path, "1");
  Datasheet sheet;
  sheet.source = path;
  sheet.model_name = top.Text("model");
  if (!top.Has("cylinders")) {
    sheet.cylinders.emplace_back();
    CylinderReader(sheet.cylinders.back()).Read(top);
    return sheet;
  }
  const YAML::Node all = top.Get("cylinders");
  if (!all.IsMap() || all.size() == 0) {
    throw InputError(path + ":" + LineOf(all) + ": cylinders must map names to cylinders");
  }
  for (const auto& entry : all) {
    const std::string name = entry.first.Scalar();
    if (name.empty() || name.find_first_of("/ \t\"<>&") != std::string::npos) {
      throw InputError(path + ":" + LineOf(entry.first) + ": cylinder name '" + name +
                       "' must be a word without '/', spaces or XML characters");
    }
    sheet.cylinders.emplace_back();
    sheet.cylinders.back().name = name;
    Section c(entry.second, "cylinders." + name, path, LineOf(entry.first));
    CylinderReader(sheet.cylinders.back()).Read(c);
  }
  top.Finish();
  return sheet;
}

}  // namespace nhms
