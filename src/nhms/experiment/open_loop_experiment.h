#pragma once
// An open-loop experiment for system identification (docs/interfaces.md, nhms-sim --open-loop): the
// plant driven by a voltage schedule, sampled once per control period.

#include <ostream>
#include <string>
#include <vector>

#include "nhms/core/control_period.h"
#include "nhms/experiment/voltage_schedule.h"
#include "nhms/plant/plant.h"

namespace nhms {

struct OpenLoopOptions {
  double rate_hz = 1 / kDefaultControlPeriodS;  // output rows per second of simulated time
  double duration_s = 0;  // s; 0: until the schedule's last t (whose u then holds for nothing)
};

// The voltage columns the plant's schedule must have (VoltageSchedule): "u" for one cylinder, the
// cylinders' names for several.
std::vector<std::string> VoltageColumns(const Plant& plant);
// The output header for the plant, SI: t (s), then the state columns of PlantState by their one
// list (core/plant_state_fields.h): "t,y,v,z,x_v,w_v,p_a,p_b,f_friction,f_hydraulic" (s, m, m/s,
// m, 1, 1/s, Pa, Pa, N, N) for one cylinder; for several each state column once per cylinder N,
// as "t,N1/y,...,N2/y,...".
std::string OpenLoopHeader(const Plant& plant);

// MuJoCo steps per control period. InputError unless the rate's period is a whole number of the
// plant's timesteps and the duration is within 0 .. kMaxScheduleTimeS. RunOpenLoopExperiment
// checks this first; a program calls it before it creates the output, to leave none when refused.
long long CheckOpenLoopOptions(const Plant& plant, const OpenLoopOptions& options);

// Runs the plant from its present state; t = 0 is now. Writes the header and one row per control
// period, the first at t = 0, the last at the last whole period within the duration. A row of
// the schedule takes effect at the first MuJoCo step at or after its t (exactly at t when t lies
// on the step grid). InputError if the schedule has not one voltage column per cylinder, the
// rate's period is not a whole number of MuJoCo timesteps or nothing would run; RuntimeFault from
// the plant, with the rows before it already written.
void RunOpenLoopExperiment(Plant& plant, const VoltageSchedule& schedule,
                           const OpenLoopOptions& options, std::ostream& out);

}  // namespace nhms
