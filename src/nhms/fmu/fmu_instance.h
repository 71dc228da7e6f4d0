#pragma once
// One instance of an nhms plant's FMU (docs/fmu.md): the plant of the model in the FMU's
// resources/, its parameters and held inputs, stepped a whole number of MuJoCo timesteps per
// communication step. Independent of every other instance: its own Plant (mjModel, mjData,
// plugins, callback registration). Every refusal is an InputError, every fault of the plant a
// RuntimeFault, each with one line that fmi2_functions.cc hands to the importer's logger.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nhms/fmu/fmu_variables.h"
#include "nhms/plant/plant.h"

namespace nhms {

class FmuInstance {
 public:
  // `resource_location` is the FMU's resources/ folder as a file: URI (FMI 2.0 2.1.5). InputError
  // if the model is not there or not loadable, or `guid` is not the model's (FmuGuid).
  FmuInstance(const std::string& guid, const std::string& resource_location);

  void SetupExperiment(double start_time_s);
  void EnterInitializationMode();
  // Builds the plant with the parameters set so far: InputError naming one the model refuses.
  void ExitInitializationMode();
  // Back to the state right after instantiation: parameters and inputs the model's.
  void Reset();

  // By value reference. Inputs any time; never outputs. Parameters any time: between steps the
  // plant is rebuilt with the new value (and checked as a model file is) and continues from its
  // state; refused, nothing changes.
  void SetReal(unsigned value_reference, double value);
  double GetReal(unsigned value_reference);

  // Steps [t, t + h): t must be the instance's time, h a whole number of the model's timesteps.
  void DoStep(double t, double h);
  double time() const;  // s

  // The instance's whole state, for fmi2GetFMUstate and its serialisation.
  struct State {
    Plant::Snapshot plant;
    std::vector<double> values;  // by value reference (inputs, parameters; outputs 0)
    double start_time = 0;
  };
  State GetState() const;
  // InputError unless the state is one of an instance of the same model; a state of other
  // parameter values brings them back too.
  void SetState(const State& state);
  std::string Serialize(const State& state) const;
  State Deserialize(const std::string& bytes) const;

  const std::vector<FmuVariable>& variables() const { return variables_; }

 private:
  enum class Phase { kInstantiated, kInitialization, kStepping };
  const FmuVariable& VariableOf(unsigned value_reference) const;
  Plant& CurrentPlant();  // rebuilt first if a parameter changed
  // A plant of the model with these values of the parameters; InputError if the model refuses one.
  std::unique_ptr<Plant> BuildPlant(const std::vector<double>& values) const;
  bool Overridden(const std::vector<double>& values) const;  // a parameter not the model's
  // plant_ rebuilt with `values` (all variables), in `state`; nothing changed if refused.
  void Retune(const std::vector<double>& values, const Plant::Snapshot& state);
  void RequireStepping(const char* call) const;

  std::string model_path_;
  std::string guid_;
  std::vector<FmuVariable> variables_;
  std::vector<double> values_;  // by value reference
  std::unique_ptr<Plant> plant_;
  bool plant_stale_ = false;       // a parameter changed since plant_ was built
  bool plant_overridden_ = false;  // plant_ has parameters other than the model's
  Phase phase_ = Phase::kInstantiated;
  double start_time_ = 0;
};

}  // namespace nhms
