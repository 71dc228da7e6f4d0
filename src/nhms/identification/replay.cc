#include "nhms/identification/replay.h"

#include <cmath>

#include "nhms/plant/plant.h"

namespace nhms {

Replay ReplayRecord(const std::string& model_path, const PlantOverrides& values,
                    const Record& record) {
  const auto plant = Plant::FromFile(model_path, values);
  plant->Reset();
  // The first measurement is the start: at rest (spool centred, no bristle deflection), where a
  // record should begin; the noise of that one sample is the start's error.
  PlantState start = plant->Truth();
  start.y = record.y[0];
  start.v = 0;
  start.p_a = record.p_a[0];
  start.p_b = record.p_b[0];
  plant->SetState(start);
  Replay out;
  out.y.reserve(record.size());
  out.p_a.reserve(record.size());
  out.p_b.reserve(record.size());
  for (std::size_t k = 0; k < record.size(); ++k) {
    const PlantState s = plant->Truth();
    out.y.push_back(s.y);
    out.p_a.push_back(s.p_a);
    out.p_b.push_back(s.p_b);
    if (k + 1 < record.size()) plant->AdvanceVoltage(record.u[k], record.period_s);
  }
  return out;
}

std::vector<double> Nrmse(const Record& record, const Replay& replay) {
  const std::vector<double>* measured[] = {&record.y, &record.p_a, &record.p_b};
  const std::vector<double>* simulated[] = {&replay.y, &replay.p_a, &replay.p_b};
  std::vector<double> out;
  for (int s = 0; s < 3; ++s) {
    const std::vector<double>& m = *measured[s];
    double mean = 0;
    for (double x : m) mean += x;
    mean /= static_cast<double>(m.size());
    double err = 0, spread = 0;
    for (std::size_t k = 0; k < m.size(); ++k) {
      err += (m[k] - (*simulated[s])[k]) * (m[k] - (*simulated[s])[k]);
      spread += (m[k] - mean) * (m[k] - mean);
    }
    out.push_back(spread > 0 ? std::sqrt(err / spread) : INFINITY);
  }
  return out;
}

}  // namespace nhms
