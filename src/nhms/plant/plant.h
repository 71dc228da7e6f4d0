#pragma once
// The plant: an MJCF load stepped by MuJoCo's RK4 with the HydraulicActuator and LuGreFriction
// plugins applying their forces inside the step. One Plant owns one mjModel and one mjData;
// several may live in one process.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "nhms/core/signals.h"
#include "nhms/plant/plant_parameters.h"
#include "nhms/plant/plant_overrides.h"
#include "nhms/plant/sensor_noise.h"

namespace nhms {

// The whole 7-state truth (docs/model.md "States") plus the two forces on the load.
struct PlantState {
  double t = 0;
  double y = 0, v = 0;      // m, m/s
  double z = 0;             // bristle deflection, m
  double x_v = 0, w_v = 0;  // spool position (normalised), rate (1/s)
  double p_a = 0, p_b = 0;  // Pa
  double f_friction = 0;    // N, LuGre F_f (in the direction of v; acts on the load as -F_f)
  double f_hydraulic = 0;   // N, A p_L (the held A p_L while the inner loop is ideal)
};

class Plant {
 public:
  // Loads the model, applies the overrides (none: the file exactly as written) and validates
  // the result; throws InputError naming the file and the problem.
  static std::unique_ptr<Plant> FromFile(const std::string& path,
                                         const PlantOverrides& overrides = {});
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Back to the initial state of docs/model.md: everything at rest, p_A = p_B = p_S / 2; time 0,
  // valve mode, sensor noise generator reseeded.
  void Reset();

  // Puts the plant in state s (t and the forces are ignored), e.g. an operating point to
  // identify around. InputError if a value is not finite.
  void SetState(const PlantState& s);

  // Holds the valve voltage over `duration` s (a whole number of MuJoCo timesteps).
  // Non-finite u is refused with InputError; a state that stops being finite raises
  // RuntimeFault with the time and the last finite state.
  void AdvanceVoltage(double u_volts, double duration);

  // Ideal inner loop: the load pressure is held at p_l (Pa) over `duration`, valve and
  // chambers bypassed, to measure an outer loop alone. The chamber pressures are set to
  // mean +- p_l/2 (the sensors read p_L = p_l) and frozen with the spool.
  void AdvanceLoadPressure(double p_l, double duration);

  SensorSample Sense();  // at the current time, with SensorNoise applied
  PlantState Truth() const;

  // Replaces the model's sensor noise. InputError if a deviation or quantum is negative or not
  // finite.
  void SetSensorNoise(const SensorNoise& noise);
  const PlantParameters& parameters() const { return params_; }
  double timestep() const;                // MuJoCo's, s
  double time() const;                    // since Reset, s (steps taken times timestep)
  const std::string& source() const;      // the model file
  const mjModel* model() const { return model_; }  // registered: its callbacks route here
  const mjData* data() const { return data_; }

 private:
  Plant(mjModel* model, const std::string& source);
  long long StepsIn(double duration) const;
  void Step(long long n);
  [[noreturn]] void Fault(bool mujoco_reset);
  struct Impl;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  PlantParameters params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nhms
