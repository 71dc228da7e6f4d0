#include "nhms/plant/plant.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>
#include <sstream>
#include <vector>

#include "nhms/core/errors.h"
#include "nhms/core/input_file.h"
#include "nhms/core/message_text.h"
#include "nhms/core/whole_steps.h"
#include "nhms/plant/callback_registry.h"
#include "nhms/plant/cylinder_parts.h"
#include "nhms/plant/hydraulic_actuator.h"
#include "nhms/plant/lugre_friction.h"
#include "nhms/plant/mujoco_warnings.h"

namespace nhms {
namespace {

// The MuJoCo timesteps a model may have, s (docs/interfaces.md, Input limits): the project's is
// 2.5e-4. Below 1 us a simulated second takes over 10^6 steps; a step of a second is coarse
// enough for a slow slide of the load alone (tests/plant/lugre_friction_test.cc: 0.5 s).
constexpr double kMinTimestepS = 1e-6;
constexpr double kMaxTimestepS = 1;

// MuJoCo's error text, e.g. "Error: ...\nElement 'joint', line 5", as one line.
std::string OneLine(std::string text) {
  if (text.rfind("Error: ", 0) == 0) text.erase(0, 7);
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

std::string Describe(const PlantState& s) {
  return "y=" + FormatNumber(s.y) + " m v=" + FormatNumber(s.v) + " m/s z=" + FormatNumber(s.z) +
         " m x_v=" + FormatNumber(s.x_v) + " w_v=" + FormatNumber(s.w_v) +
         " 1/s p_a=" + FormatNumber(s.p_a) + " Pa p_b=" + FormatNumber(s.p_b) + " Pa";
}

bool AllFinite(const mjtNum* x, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) return false;
  }
  return true;
}

// MuJoCo 2.2.2 answers a bad qpos/qvel/qacc/ctrl by resetting mjData and counting a warning.
bool MujocoFoundBadState(const mjData* d) {
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_BADCTRL}) {
    if (d->warning[w].number > 0) return true;
  }
  return false;
}

double Perturb(double x, double stddev, double quantum, std::mt19937_64& rng,
               std::normal_distribution<double>& normal) {
  if (stddev > 0) x += stddev * normal(rng);
  if (quantum > 0) x = quantum * std::round(x / quantum);
  return x;
}

void CheckNoise(double value, const char* name) {
  if (!std::isfinite(value) || value < 0) {
    throw InputError(std::string("sensor noise: ") + name + " must be finite and >= 0");
  }
}

}  // namespace

// One cylinder and its load: its own parameters, plugins and joint.
struct Plant::Cylinder {
  CylinderParts parts;
  PlantParameters params;
  std::unique_ptr<LuGreFriction> friction;
  std::unique_ptr<HydraulicActuator> hydraulics;
  int position_adr = 0, velocity_adr = 0;  // qpos, qvel index of its joint
};

struct Plant::Impl {
  std::string source;
  std::vector<Cylinder> cylinders;  // in the model's order, at least one
  CallbackRegistry::Registration registration;
  long long steps = 0;  // since Reset

  // The state before the step in progress: what a fault reports and restores.
  std::vector<mjtNum> last_qpos, last_qvel, last_act;

  SensorNoise noise;
  std::mt19937_64 rng;
  std::normal_distribution<double> normal;
};

std::unique_ptr<Plant> Plant::FromFile(const std::string& path, const PlantOverrides& overrides) {
  CaptureMujocoWarnings();
  RequireBoundedRegularFile(path, "model file (MJCF)", kMaxModelBytes);
  char error[1024] = "";
  mjModel* m = nullptr;
  {
    static std::mutex parser_mutex;  // MuJoCo 2.2.2's XML parser keeps global state
    std::lock_guard<std::mutex> lock(parser_mutex);
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  }
  TakeMujocoWarning();  // load-time warnings; the checks below judge the values themselves
  if (m == nullptr) throw InputError(path + ": " + OneLine(error));
  try {
    ApplyOverrides(m, overrides, path);
  } catch (...) {
    mj_deleteModel(m);
    throw;
  }
  return std::unique_ptr<Plant>(new Plant(m, path));
}

Plant::Plant(mjModel* model, const std::string& source) : model_(model) {
  try {
    if (model_->opt.integrator != mjINT_RK4) {
      throw InputError(source + ": option integrator must be \"RK4\" (docs/model.md, Numerics)");
    }
    // MuJoCo accepts timestep="0" and then steps a frozen plant forever.
    if (!(model_->opt.timestep > 0) || !std::isfinite(model_->opt.timestep)) {
      throw InputError(source + ": option timestep must be a finite number of seconds > 0 (got " +
                       std::to_string(model_->opt.timestep) + ")");
    }
    // And within what a run can step: 1e-12 s would take 10^12 MuJoCo steps a simulated second.
    if (model_->opt.timestep < kMinTimestepS || model_->opt.timestep > kMaxTimestepS) {
      throw InputError(source + ": option timestep " + FormatNumber(model_->opt.timestep, 6) +
                       " s must be >= " + FormatNumber(kMinTimestepS) + " s and <= " +
                       FormatNumber(kMaxTimestepS) + " s (a simulated second would take " +
                       FormatNumber(1 / model_->opt.timestep, 3) + " MuJoCo steps)");
    }
    // The plugins compute their states' rates and forces in mjcb_passive; MuJoCo's actuator
    // stage would overwrite those rates.
    if (model_->opt.disableflags & mjDSBL_PASSIVE) {
      throw InputError(source + ": option flag passive must stay enabled (the plugins run in it)");
    }
    if (!(model_->opt.disableflags & mjDSBL_ACTUATION)) {
      throw InputError(source +
                       ": option flag actuation must be \"disable\" (the plugins "
                       "compute their states' rates themselves)");
    }
    impl_ = std::make_unique<Impl>();
    impl_->source = source;
    std::vector<CallbackRegistry::Load> loads;
    for (const CylinderParts& parts : FindCylinders(model_, source)) {
      Cylinder c;
      c.parts = parts;
      c.params = PlantParameters::FromModel(model_, parts, source);
      c.friction = LuGreFriction::Create(model_, c.params, parts, source);
      c.hydraulics = HydraulicActuator::Create(model_, c.params, parts, source);
      c.position_adr = model_->jnt_qposadr[parts.joint];
      c.velocity_adr = model_->jnt_dofadr[parts.joint];
      loads.push_back({c.velocity_adr, {c.friction.get(), c.hydraulics.get()}});
      impl_->cylinders.push_back(std::move(c));
    }
    impl_->noise = impl_->cylinders.front().params.sensor_noise;
    impl_->last_qpos.resize(model_->nq);
    impl_->last_qvel.resize(model_->nv);
    impl_->last_act.resize(model_->na);
    data_ = mj_makeData(model_);
    if (data_ == nullptr) throw RuntimeFault(source + ": MuJoCo could not allocate mjData");
    impl_->registration = CallbackRegistry::Register(model_, loads);
  } catch (...) {
    impl_.reset();
    if (data_ != nullptr) mj_deleteData(data_);
    mj_deleteModel(model_);
    throw;
  }
  Reset();
}

Plant::~Plant() {
  impl_.reset();  // unregisters the callbacks before the model goes
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void Plant::Reset() {
  mj_resetData(model_, data_);
  for (const Cylinder& c : impl_->cylinders) {
    c.hydraulics->UseValve();
    HydraulicActuator::State chambers;
    chambers.p_a = chambers.p_b = 0.5 * c.params.supply_pressure;
    c.hydraulics->SetState(data_, chambers);
  }
  impl_->steps = 0;
  impl_->rng.seed(impl_->noise.seed);
  impl_->normal.reset();
}

void Plant::SetState(const PlantState& s) {
  const Cylinder& c = Single();
  for (double x : {s.y, s.v, s.z, s.x_v, s.w_v, s.p_a, s.p_b}) {
    if (!std::isfinite(x)) throw InputError("plant state must be finite: " + Describe(s));
  }
  data_->qpos[c.position_adr] = s.y;
  data_->qvel[c.velocity_adr] = s.v;
  c.friction->SetBristleDeflection(data_, s.z);
  c.hydraulics->SetState(data_, {s.x_v, s.w_v, s.p_a, s.p_b});
}

const Plant::Cylinder& Plant::Single() const {
  const std::vector<Cylinder>& cylinders = impl_->cylinders;
  if (cylinders.size() == 1) return cylinders.front();
  std::string names;
  for (const Cylinder& c : cylinders) names += (names.empty() ? "'" : ", '") + c.parts.name + "'";
  throw InputError(impl_->source + ": the model has " + std::to_string(cylinders.size()) +
                   " cylinders (" + names +
                   "); the closed loop (controllers, nhms-sim over LCM, nhms-run, nhms-sweep) "
                   "drives one, several run open loop only (nhms-sim --open-loop)");
}

long long Plant::StepsIn(double duration) const {
  return RequireWholeTimesteps("plant: duration", duration, timestep(), impl_->source);
}

void Plant::AdvanceVoltage(double u_volts, double duration) {
  const Cylinder& c = Single();
  if (!std::isfinite(u_volts)) {
    throw InputError("plant: valve voltage u must be finite (got " + std::to_string(u_volts) + ")");
  }
  const long long n = StepsIn(duration);
  UseVoltage(c, u_volts);
  Step(n);
}

void Plant::AdvanceVoltages(const std::vector<double>& u_volts, double duration) {
  const std::vector<Cylinder>& cylinders = impl_->cylinders;
  if (u_volts.size() != cylinders.size()) {
    throw InputError("plant: " + std::to_string(u_volts.size()) + " valve voltages for " +
                     std::to_string(cylinders.size()) + " cylinders");
  }
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    if (!std::isfinite(u_volts[i])) {
      const std::string& name = cylinders[i].parts.name;
      throw InputError("plant: valve voltage u" +
                       (name.empty() ? "" : " of cylinder '" + name + "'") +
                       " must be finite (got " + std::to_string(u_volts[i]) + ")");
    }
  }
  const long long n = StepsIn(duration);
  for (std::size_t i = 0; i < cylinders.size(); ++i) UseVoltage(cylinders[i], u_volts[i]);
  Step(n);
}

void Plant::SetExternalForce(int cylinder, double force_newtons) {
  const Cylinder& c = impl_->cylinders.at(cylinder);
  if (!std::isfinite(force_newtons)) {
    throw InputError("plant: external force" +
                     (c.parts.name.empty() ? "" : " on cylinder '" + c.parts.name + "'") +
                     " must be finite (got " + std::to_string(force_newtons) + ")");
  }
  data_->qfrc_applied[c.velocity_adr] = force_newtons;
}

Plant::Snapshot Plant::Save() const {
  Snapshot s;
  s.steps = impl_->steps;
  s.mujoco_time = data_->time;
  s.qpos.assign(data_->qpos, data_->qpos + model_->nq);
  s.qvel.assign(data_->qvel, data_->qvel + model_->nv);
  s.act.assign(data_->act, data_->act + model_->na);
  s.ctrl.assign(data_->ctrl, data_->ctrl + model_->nu);
  s.qfrc_applied.assign(data_->qfrc_applied, data_->qfrc_applied + model_->nv);
  s.qacc_warmstart.assign(data_->qacc_warmstart, data_->qacc_warmstart + model_->nv);
  std::ostringstream noise;
  noise << impl_->rng << ' ' << impl_->normal;
  s.noise_generator = noise.str();
  return s;
}

void Plant::Restore(const Snapshot& s) {
  const auto size = [](const std::vector<mjtNum>& v) { return static_cast<int>(v.size()); };
  if (size(s.qpos) != model_->nq || size(s.qvel) != model_->nv || size(s.act) != model_->na ||
      size(s.ctrl) != model_->nu || size(s.qfrc_applied) != model_->nv ||
      size(s.qacc_warmstart) != model_->nv || s.steps < 0) {
    throw InputError(impl_->source + ": the plant snapshot is not one of this model");
  }
  std::mt19937_64 rng;
  std::normal_distribution<double> normal;
  std::istringstream noise(s.noise_generator);
  noise >> rng >> normal;
  if (!noise) {
    throw InputError(impl_->source + ": the plant snapshot's noise generator is unreadable");
  }
  impl_->steps = s.steps;
  data_->time = s.mujoco_time;
  std::copy(s.qpos.begin(), s.qpos.end(), data_->qpos);
  std::copy(s.qvel.begin(), s.qvel.end(), data_->qvel);
  std::copy(s.act.begin(), s.act.end(), data_->act);
  std::copy(s.ctrl.begin(), s.ctrl.end(), data_->ctrl);
  std::copy(s.qfrc_applied.begin(), s.qfrc_applied.end(), data_->qfrc_applied);
  std::copy(s.qacc_warmstart.begin(), s.qacc_warmstart.end(), data_->qacc_warmstart);
  impl_->rng = rng;
  impl_->normal = normal;
}

void Plant::UseVoltage(const Cylinder& c, double u_volts) {
  c.hydraulics->UseValve();
  data_->ctrl[c.hydraulics->spool_actuator()] = u_volts;
}

void Plant::AdvanceLoadPressure(double p_l, double duration) {
  if (!std::isfinite(p_l)) {
    throw InputError("plant: load pressure p_L must be finite (got " + std::to_string(p_l) + ")");
  }
  const long long n = StepsIn(duration);
  // The chambers show the held load pressure about their mean, so the pressure sensors read
  // p_L = p_l as a perfect inner loop would deliver it; then they stay frozen.
  HydraulicActuator& hydraulics = *Single().hydraulics;
  HydraulicActuator::State chambers = hydraulics.StateOf(data_);
  const double mean = 0.5 * (chambers.p_a + chambers.p_b);
  chambers.p_a = mean + 0.5 * p_l;
  chambers.p_b = mean - 0.5 * p_l;
  hydraulics.SetState(data_, chambers);
  hydraulics.HoldLoadPressure(p_l);
  Step(n);
}

void Plant::Step(long long n) {
  Impl& s = *impl_;
  for (long long i = 0; i < n; ++i) {
    std::copy_n(data_->qpos, model_->nq, s.last_qpos.begin());
    std::copy_n(data_->qvel, model_->nv, s.last_qvel.begin());
    std::copy_n(data_->act, model_->na, s.last_act.begin());
    mj_step(model_, data_);
    ++s.steps;
    const bool mujoco_reset = MujocoFoundBadState(data_);
    if (mujoco_reset || !AllFinite(data_->qpos, model_->nq) ||
        !AllFinite(data_->qvel, model_->nv) || !AllFinite(data_->act, model_->na)) {
      Fault(mujoco_reset);
    }
  }
}

void Plant::Fault(bool mujoco_reset) {
  Impl& s = *impl_;
  std::string what = "t=" + FormatNumber(time()) + " s: ";
  what += mujoco_reset ? "MuJoCo found a bad state (" + OneLine(TakeMujocoWarning()) + ")"
                       : "plant state not finite (" + DescribeTruth() + ")";
  // Back to the last finite state, so that Truth() reports it and the plant stays usable.
  std::copy(s.last_qpos.begin(), s.last_qpos.end(), data_->qpos);
  std::copy(s.last_qvel.begin(), s.last_qvel.end(), data_->qvel);
  std::copy(s.last_act.begin(), s.last_act.end(), data_->act);
  for (mjWarningStat& warning : data_->warning) warning = mjWarningStat{};
  --s.steps;
  throw RuntimeFault(what + "; last finite state at t=" + FormatNumber(time()) +
                     " s: " + DescribeTruth());
}

std::string Plant::DescribeTruth() const {
  if (cylinders() == 1) return Describe(Truth(0));
  std::string text;
  for (int i = 0; i < cylinders(); ++i) {
    text += (i == 0 ? "" : "; ") + cylinder_name(i) + ": " + Describe(Truth(i));
  }
  return text;
}

SensorSample Plant::Sense() {
  Impl& s = *impl_;
  const Cylinder& c = Single();
  const SensorNoise& n = s.noise;
  SensorSample sample;
  sample.t = time();
  sample.y =
      Perturb(data_->qpos[c.position_adr], n.position_std, n.position_quantum, s.rng, s.normal);
  sample.v =
      Perturb(data_->qvel[c.velocity_adr], n.velocity_std, n.velocity_quantum, s.rng, s.normal);
  const HydraulicActuator::State h = c.hydraulics->StateOf(data_);
  sample.p_a = Perturb(h.p_a, n.pressure_std, n.pressure_quantum, s.rng, s.normal);
  sample.p_b = Perturb(h.p_b, n.pressure_std, n.pressure_quantum, s.rng, s.normal);
  return sample;
}

PlantState Plant::Truth() const {
  Single();  // refuses a model with several cylinders
  return Truth(0);
}

PlantState Plant::Truth(int cylinder) const {
  const Cylinder& c = impl_->cylinders.at(cylinder);
  PlantState state;
  state.t = time();
  state.y = data_->qpos[c.position_adr];
  state.v = data_->qvel[c.velocity_adr];
  state.z = c.friction->BristleDeflection(data_);
  const HydraulicActuator::State h = c.hydraulics->StateOf(data_);
  state.x_v = h.x_v;
  state.w_v = h.w_v;
  state.p_a = h.p_a;
  state.p_b = h.p_b;
  state.f_friction = c.friction->Force(data_);
  state.f_hydraulic = c.hydraulics->Force(data_);
  return state;
}

void Plant::SetSensorNoise(const SensorNoise& noise) {
  CheckNoise(noise.position_std, "position_std");
  CheckNoise(noise.velocity_std, "velocity_std");
  CheckNoise(noise.pressure_std, "pressure_std");
  CheckNoise(noise.position_quantum, "position_quantum");
  CheckNoise(noise.velocity_quantum, "velocity_quantum");
  CheckNoise(noise.pressure_quantum, "pressure_quantum");
  // Within the scale of what is measured, as a model's sensor_* numerics (sensor_noise.h).
  const PlantParameters& p = parameters();
  if (const auto beyond = FirstNoiseBeyondScale(noise, p.stroke, p.supply_pressure)) {
    throw InputError(std::string("sensor noise: ") + beyond->name +
                     " must be <= " + FormatNumber(beyond->limit, 6) + ", " + beyond->of +
                     " (got " + FormatNumber(beyond->value, 6) + ")");
  }
  impl_->noise = noise;
  impl_->rng.seed(noise.seed);
  impl_->normal.reset();
}

const PlantParameters& Plant::parameters() const { return Single().params; }

const CylinderParts& Plant::parts() const { return Single().parts; }

const PlantParameters& Plant::parameters(int cylinder) const {
  return impl_->cylinders.at(cylinder).params;
}

int Plant::cylinders() const { return static_cast<int>(impl_->cylinders.size()); }

const std::string& Plant::cylinder_name(int cylinder) const {
  return impl_->cylinders.at(cylinder).parts.name;
}

double Plant::timestep() const { return model_->opt.timestep; }

double Plant::time() const { return static_cast<double>(impl_->steps) * timestep(); }

const std::string& Plant::source() const { return impl_->source; }

}  // namespace nhms
