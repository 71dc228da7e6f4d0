#pragma once
// The model's answer to a record's voltages (simulation error, docs/identification.md): the plant
// of the model file with some parameters set, started in the record's first measured state, driven
// open loop by the recorded u, its true y, p_A and p_B at each sample time.

#include <string>
#include <vector>

#include "nhms/identification/record.h"
#include "nhms/plant/plant_overrides.h"

namespace nhms {

struct Replay {
  std::vector<double> y, p_a, p_b;  // at the record's t
};

// InputError for a model that is refused with these values (e.g. a parameter out of its bounds
// of docs/model.md), RuntimeFault when the plant stops being finite on the way.
Replay ReplayRecord(const std::string& model_path, const PlantOverrides& values,
                    const Record& record);

// The record's signals the fit compares, in order.
inline constexpr const char* kFittedSignals[] = {"y", "p_a", "p_b"};

// ||measured - simulated|| / ||measured - mean(measured)|| per signal (0: a perfect fit; 1: no
// better than the mean), in the order of kFittedSignals.
std::vector<double> Nrmse(const Record& record, const Replay& replay);

}  // namespace nhms
