#pragma once
// One closed-loop run, sample by sample at the control rate: what the plant measured, what the
// controller wanted and did. The same record comes from an in-process run, an LCM run, or a log.

#include <string>
#include <vector>

#include "nhms/control/controller.h"
#include "nhms/core/signals.h"

namespace nhms {

struct TraceSample {
  SensorSample sensor;         // y, v, p_a, p_b at t_k
  ControllerState controller;  // reference, errors, estimates, p_Ld, u at t_k
  double tracking_error() const { return sensor.y - controller.reference.y; }
};

struct RunTrace {
  std::string controller;  // "casc-lugre", "casc", "pi"
  std::string transport;   // "inproc", "lcm", "log"
  bool ideal_inner_loop = false;
  // The valve's range the plant ran with, V: the plant's in process, its sim's status otherwise
  // (0: no status came); saturation is judged against it.
  double u_max = 0;
  // The sim's mode, "lockstep" or "realtime", where a log says it (its sim status); else empty.
  std::string sim_mode;
  double wall_time_s = 0;
  std::vector<TraceSample> samples;
};

}  // namespace nhms
