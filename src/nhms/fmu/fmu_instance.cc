#include "nhms/fmu/fmu_instance.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "nhms/core/errors.h"
#include "nhms/core/message_text.h"
#include "nhms/core/whole_steps.h"
#include "nhms/fmu/model_description.h"
#include "nhms/plant/plant_overrides.h"

namespace nhms {
namespace {

using Causality = FmuVariable::Causality;
using Quantity = FmuVariable::Quantity;

// The folder a file: URI names: "file:///a/b", "file://localhost/a/b", "file:/a/b"; %XX decoded.
std::string FolderOf(const std::string& uri) {
  std::string path;
  if (uri.rfind("file:///", 0) == 0) {
    path = uri.substr(7);
  } else if (uri.rfind("file://localhost/", 0) == 0) {
    path = uri.substr(16);
  } else if (uri.rfind("file:/", 0) == 0) {
    path = uri.substr(5);
  } else {
    throw InputError("fmuResourceLocation '" + uri + "' is not a file: URI of a local folder");
  }
  std::string decoded;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '%' && i + 2 < path.size()) {
      decoded += static_cast<char>(std::stoi(path.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      decoded += path[i];
    }
  }
  while (decoded.size() > 1 && decoded.back() == '/') decoded.pop_back();
  return decoded;
}

// The shortest text that reads back as x.
std::string Shortest(double x) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot read the FMU's model (resources/" + kFmuModelResource +
                     " missing: was the FMU extracted whole?)");
  }
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The serialised state's layout: a tag, the GUID, then the numbers (native byte order: a state
// goes back into the same FMU binary on the same kind of machine).
constexpr char kStateTag[] = "nhms-fmu state 1";

class Writer {
 public:
  template <typename T>
  void Put(const T& x) {
    out_.append(reinterpret_cast<const char*>(&x), sizeof x);
  }
  void Put(const std::string& s) {
    Put(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  void Put(const std::vector<double>& v) {
    Put(static_cast<std::uint64_t>(v.size()));
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  std::string bytes() && { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T Get() {
    T x;
    Take(&x, sizeof x);
    return x;
  }
  std::string GetString() {
    const auto n = Get<std::uint64_t>();
    if (n > bytes_.size() - at_) Fail();
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::vector<double> GetVector() {
    const auto n = Get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(double)) Fail();
    std::vector<double> v(n);
    Take(v.data(), n * sizeof(double));
    return v;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void Take(void* to, std::size_t n) {
    if (n > bytes_.size() - at_) Fail();
    std::memcpy(to, bytes_.data() + at_, n);
    at_ += n;
  }
  [[noreturn]] void Fail() const {
    throw InputError("fmi2DeSerializeFMUstate: the bytes end early: not a serialised nhms state");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

FmuInstance::FmuInstance(const std::string& guid, const std::string& resource_location) {
  model_path_ = FolderOf(resource_location) + "/" + kFmuModelResource;
  guid_ = FmuGuid(ReadFile(model_path_));
  if (guid != guid_) {
    throw InputError("GUID " + guid + " is not this FMU's " + guid_ + " (made from " + model_path_ +
                     "): the modelDescription.xml read is another model's");
  }
  plant_ = Plant::FromFile(model_path_);
  variables_ = FmuVariables(*plant_);
  Reset();
}

void FmuInstance::Reset() {
  values_.clear();
  for (const FmuVariable& v : variables_) values_.push_back(v.start);
  // A plant built with other parameters is rebuilt with the model's when next needed.
  plant_stale_ = plant_overridden_;
  if (!plant_stale_) plant_->Reset();
  phase_ = Phase::kInstantiated;
  start_time_ = 0;
}

const FmuVariable& FmuInstance::VariableOf(unsigned value_reference) const {
  if (value_reference >= variables_.size()) {
    throw InputError("value reference " + std::to_string(value_reference) +
                     " is no variable of this FMU (0 .. " + std::to_string(variables_.size() - 1) +
                     ")");
  }
  return variables_[value_reference];
}

void FmuInstance::SetupExperiment(double start_time_s) {
  if (phase_ != Phase::kInstantiated) {
    throw InputError("fmi2SetupExperiment: only before fmi2EnterInitializationMode");
  }
  if (!std::isfinite(start_time_s)) {
    throw InputError("fmi2SetupExperiment: startTime must be finite (got " +
                     FormatNumber(start_time_s) + ")");
  }
  start_time_ = start_time_s;
}

void FmuInstance::EnterInitializationMode() {
  if (phase_ != Phase::kInstantiated) {
    throw InputError("fmi2EnterInitializationMode: the instance is initialised already");
  }
  phase_ = Phase::kInitialization;
}

void FmuInstance::ExitInitializationMode() {
  if (phase_ != Phase::kInitialization) {
    throw InputError("fmi2ExitInitializationMode: only after fmi2EnterInitializationMode");
  }
  CurrentPlant();
  phase_ = Phase::kStepping;
}

std::unique_ptr<Plant> FmuInstance::BuildPlant(const std::vector<double>& values) const {
  PlantOverrides overrides;
  for (const FmuVariable& v : variables_) {
    if (v.causality == Causality::kParameter && values[v.value_reference] != v.start) {
      overrides.push_back({v.name, ParameterOverride::Kind::kValue, values[v.value_reference]});
    }
  }
  // The model's own check of every value (bounds, p_S > p_T, chamber volumes over the stroke).
  return Plant::FromFile(model_path_, overrides);
}

bool FmuInstance::Overridden(const std::vector<double>& values) const {
  for (const FmuVariable& v : variables_) {
    if (v.causality == Causality::kParameter && values[v.value_reference] != v.start) return true;
  }
  return false;
}

Plant& FmuInstance::CurrentPlant() {
  if (plant_stale_) {
    plant_ = BuildPlant(values_);
    plant_overridden_ = Overridden(values_);
    plant_stale_ = false;
  }
  return *plant_;
}

void FmuInstance::Retune(const std::vector<double>& values, const Plant::Snapshot& state) {
  std::unique_ptr<Plant> tuned = BuildPlant(values);  // throws before anything changed
  tuned->Restore(state);
  plant_ = std::move(tuned);
  plant_overridden_ = Overridden(values);
  values_ = values;
}

void FmuInstance::SetReal(unsigned value_reference, double value) {
  const FmuVariable& v = VariableOf(value_reference);
  if (v.causality == Causality::kOutput) {
    throw InputError("'" + v.name + "' is an output: it cannot be set");
  }
  if (!std::isfinite(value)) {
    throw InputError("'" + v.name + "' must be finite (got " + FormatNumber(value) + ")");
  }
  if (v.causality == Causality::kParameter) {
    if (value < 0) {
      throw InputError("parameter '" + v.name + "' must be >= 0 (got " + FormatNumber(value) + ")");
    }
    if (value == values_[value_reference]) return;
    if (phase_ == Phase::kStepping) {
      // Tuned between steps: the plant rebuilt with it continues from the present state.
      std::vector<double> values = values_;
      values[value_reference] = value;
      Retune(values, plant_->Save());
      return;
    }
    plant_stale_ = true;
  }
  values_[value_reference] = value;
}

double FmuInstance::GetReal(unsigned value_reference) {
  const FmuVariable& v = VariableOf(value_reference);
  if (v.causality != Causality::kOutput) return values_[value_reference];
  if (phase_ == Phase::kInstantiated) {
    throw InputError("output '" + v.name + "' is known from fmi2EnterInitializationMode on");
  }
  const PlantState s = CurrentPlant().Truth(v.cylinder);
  switch (v.quantity) {
    case Quantity::kY:
      return s.y;
    case Quantity::kV:
      return s.v;
    case Quantity::kPressureA:
      return s.p_a;
    case Quantity::kPressureB:
      return s.p_b;
    case Quantity::kLoadPressure:
      return s.p_a - s.p_b;
    case Quantity::kSpoolPosition:
      return s.x_v;
    default:
      break;
  }
  throw std::logic_error("FmuInstance::GetReal: output of no state");
}

void FmuInstance::RequireStepping(const char* call) const {
  if (phase_ != Phase::kStepping) {
    throw InputError(std::string(call) + ": only after fmi2ExitInitializationMode");
  }
}

double FmuInstance::time() const { return start_time_ + plant_->time(); }

void FmuInstance::DoStep(double t, double h) {
  RequireStepping("fmi2DoStep");
  Plant& plant = *plant_;
  const double timestep = plant.timestep();
  if (!(std::abs(t - time()) <= 1e-6 * timestep)) {
    throw InputError("fmi2DoStep: currentCommunicationPoint " + Shortest(t) +
                     " s is not the instance's time " + Shortest(time()) + " s");
  }
  const std::optional<long long> steps = WholeSteps(h, timestep);
  if (!steps || *steps < 1) {
    throw InputError("fmi2DoStep: communicationStepSize " + Shortest(h) +
                     " s is not a whole number of the model's timestep: allowed are n x " +
                     Shortest(timestep) + " s, n = 1, 2, ...");
  }
  std::vector<double> voltages(plant.cylinders());
  for (const FmuVariable& v : variables_) {
    const double value = values_[v.value_reference];
    if (v.quantity == Quantity::kVoltage) voltages[v.cylinder] = value;
    if (v.quantity == Quantity::kExternalForce) plant.SetExternalForce(v.cylinder, value);
  }
  plant.AdvanceVoltages(voltages, static_cast<double>(*steps) * timestep);
}

FmuInstance::State FmuInstance::GetState() const {
  RequireStepping("fmi2GetFMUstate");
  return {plant_->Save(), values_, start_time_};
}

void FmuInstance::SetState(const State& state) {
  RequireStepping("fmi2SetFMUstate");
  if (state.values.size() != values_.size()) {
    throw InputError("fmi2SetFMUstate: the state is another model's (" +
                     std::to_string(state.values.size()) + " variables, this FMU has " +
                     std::to_string(values_.size()) + ")");
  }
  bool same_parameters = true;
  for (const FmuVariable& v : variables_) {
    if (v.causality == Causality::kParameter &&
        state.values[v.value_reference] != values_[v.value_reference]) {
      same_parameters = false;
    }
  }
  // The state's parameters are part of it (they are tunable): another set rebuilds the plant.
  if (same_parameters) {
    plant_->Restore(state.plant);
    values_ = state.values;
  } else {
    Retune(state.values, state.plant);
  }
  start_time_ = state.start_time;
}

std::string FmuInstance::Serialize(const State& s) const {
  Writer w;
  w.Put(std::string(kStateTag));
  w.Put(guid_);
  w.Put(s.start_time);
  w.Put(s.values);
  w.Put(s.plant.steps);
  w.Put(s.plant.mujoco_time);
  for (const std::vector<mjtNum>* v : {&s.plant.qpos, &s.plant.qvel, &s.plant.act, &s.plant.ctrl,
                                       &s.plant.qfrc_applied, &s.plant.qacc_warmstart}) {
    w.Put(*v);
  }
  w.Put(s.plant.noise_generator);
  return std::move(w).bytes();
}

FmuInstance::State FmuInstance::Deserialize(const std::string& bytes) const {
  Reader r(bytes);
  if (r.GetString() != kStateTag) {
    throw InputError("fmi2DeSerializeFMUstate: not a serialised nhms state");
  }
  const std::string guid = r.GetString();
  if (guid != guid_) {
    throw InputError("fmi2DeSerializeFMUstate: the state is of the FMU " + guid + ", not " + guid_);
  }
  State s;
  s.start_time = r.Get<double>();
  s.values = r.GetVector();
  s.plant.steps = r.Get<long long>();
  s.plant.mujoco_time = r.Get<mjtNum>();
  for (std::vector<mjtNum>* v : {&s.plant.qpos, &s.plant.qvel, &s.plant.act, &s.plant.ctrl,
                                 &s.plant.qfrc_applied, &s.plant.qacc_warmstart}) {
    *v = r.GetVector();
  }
  s.plant.noise_generator = r.GetString();
  if (!r.done()) throw InputError("fmi2DeSerializeFMUstate: bytes beyond the state");
  return s;
}

}  // namespace nhms
