#pragma once
// Operating points of the paper run for the pressure-loop analysis: casc-lugre on the paper
// scenario in process, its truth sampled once per control period, and four samples taken:
//   "rest"           t = 0: mid-stroke, at rest, p_L = 0, the spool at its overlap's edge: no
//                    flow, so no pressure feedback from the orifices (the least damped point);
//   "sine peak v"    the largest |v| of the 5 Hz sine (t < 3 s): the sine's largest flow;
//   "peak velocity"  the largest |v| of the run (a step): the largest flow, where the orifices'
//                    pressure feedback is strongest;
//   "peak pressure"  the largest |p_L| of the run: the lowest drop across the open lands.
// Each is trimmed (TrimPressureLoop) at its y, v and p_L for the plant given.

#include <string>
#include <vector>

#include "nhms/analysis/pressure_operating_point.h"
#include "nhms/control/controller_config.h"
#include "nhms/plant/plant.h"

namespace nhms {

struct PaperSample {
  double t = 0, y = 0, v = 0, p_l = 0;  // s, m, m/s, Pa
};

// The four samples of the paper run with casc-lugre on `plant` (nominal: the one to pick at).
std::vector<PaperSample> PaperOperatingSamples(Plant& plant, const ControllerConfig& config);

// The samples trimmed on `plant`'s parameters, named as above.
std::vector<PressureOperatingPoint> TrimAll(const PlantParameters& plant,
                                            const std::vector<PaperSample>& samples);

}  // namespace nhms
