#pragma once
// The plant: an MJCF model stepped by MuJoCo's RK4 with the HydraulicActuator and LuGreFriction
// plugins of each of its cylinders applying their forces inside the step. One Plant owns one
// mjModel and one mjData; several may live in one process.
//
// A model holds one cylinder or several (docs/model.md, "Cylinders"). The closed-loop paths drive
// one: Sense, Truth(), parameters(), AdvanceVoltage, AdvanceLoadPressure and SetState refuse a
// model with several (InputError) rather than pick one. The per-cylinder calls take its index.

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "nhms/core/signals.h"
#include "nhms/plant/cylinder_parts.h"
#include "nhms/plant/plant_overrides.h"
#include "nhms/plant/plant_parameters.h"
#include "nhms/plant/sensor_noise.h"

namespace nhms {

class Plant {
 public:
  // Loads the model, applies the overrides (none: the file exactly as written) and validates
  // the result; throws InputError naming the file and the problem.
  static std::unique_ptr<Plant> FromFile(const std::string& path,
                                         const PlantOverrides& overrides = {});
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Back to the initial state of docs/model.md: everything at rest, in every cylinder
  // p_A = p_B = p_S / 2; time 0, valve mode, sensor noise generator reseeded.
  void Reset();

  // Puts the plant in state s (t and the forces are ignored), e.g. an operating point to
  // identify around. InputError if a value is not finite.
  void SetState(const PlantState& s);

  // Holds the valve voltage over `duration` s (a whole number of MuJoCo timesteps).
  // Non-finite u is refused with InputError; a state that stops being finite raises
  // RuntimeFault with the time and the last finite state.
  void AdvanceVoltage(double u_volts, double duration);
  // The same for every cylinder at once: u_volts[i] to cylinder i (one voltage per cylinder).
  void AdvanceVoltages(const std::vector<double>& u_volts, double duration);

  // An external force on cylinder i's load (N, along its joint, +y), held until changed; 0 after
  // Reset. InputError if not finite.
  void SetExternalForce(int cylinder, double force_newtons);

  // What the coming steps depend on: MuJoCo's qpos, qvel, act, ctrl, qfrc_applied and the
  // constraint solver's warm start, the step count and the sensor noise generator. A plant of the
  // same model restored from it continues bit for bit (the inner-loop mode is not in it: every
  // Advance call sets its own).
  struct Snapshot {
    long long steps = 0;
    mjtNum mujoco_time = 0;  // d->time, s (summed step by step)
    std::vector<mjtNum> qpos, qvel, act, ctrl, qfrc_applied, qacc_warmstart;
    std::string noise_generator;  // the generator's and the normal distribution's text form
  };
  Snapshot Save() const;
  // InputError if the snapshot's sizes are not this model's.
  void Restore(const Snapshot& snapshot);

  // Ideal inner loop: the load pressure is held at p_l (Pa) over `duration`, valve and
  // chambers bypassed, to measure an outer loop alone. The chamber pressures are set to
  // mean +- p_l/2 (the sensors read p_L = p_l) and frozen with the spool.
  void AdvanceLoadPressure(double p_l, double duration);

  SensorSample Sense();  // at the current time, with SensorNoise applied
  PlantState Truth() const;
  PlantState Truth(int cylinder) const;

  // Replaces the model's sensor noise. InputError if a deviation or quantum is negative or not
  // finite.
  void SetSensorNoise(const SensorNoise& noise);
  const PlantParameters& parameters() const;
  const CylinderParts& parts() const;  // where its one cylinder sits in model()
  const PlantParameters& parameters(int cylinder) const;
  int cylinders() const;
  const std::string& cylinder_name(int cylinder) const;  // N; empty: the unnamed one
  double timestep() const;                               // MuJoCo's, s
  double time() const;                             // since Reset, s (steps taken times timestep)
  const std::string& source() const;               // the model file
  const mjModel* model() const { return model_; }  // registered: its callbacks route here
  const mjData* data() const { return data_; }

 private:
  Plant(mjModel* model, const std::string& source);
  struct Cylinder;
  const Cylinder& Single() const;  // the only cylinder; InputError if there are several
  void UseVoltage(const Cylinder& cylinder, double u_volts);
  std::string DescribeTruth() const;
  long long StepsIn(double duration) const;
  void Step(long long n);
  [[noreturn]] void Fault(bool mujoco_reset);
  struct Impl;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nhms
