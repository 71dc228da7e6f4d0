#include "nhms/plant/sensor_noise.h"

namespace nhms {

std::optional<NoiseBeyondScale> FirstNoiseBeyondScale(const SensorNoise& noise, double stroke_m,
                                                      double supply_pressure_pa) {
  const NoiseBeyondScale scales[] = {
      {"position_std", noise.position_std, stroke_m, "the stroke"},
      {"position_quantum", noise.position_quantum, stroke_m, "the stroke"},
      {"velocity_std", noise.velocity_std, 100 * stroke_m, "the stroke per 10 ms"},
      {"velocity_quantum", noise.velocity_quantum, 100 * stroke_m, "the stroke per 10 ms"},
      {"pressure_std", noise.pressure_std, supply_pressure_pa, "the supply pressure"},
      {"pressure_quantum", noise.pressure_quantum, supply_pressure_pa, "the supply pressure"},
  };
  for (const NoiseBeyondScale& s : scales) {
    if (s.value > s.limit) return s;
  }
  return std::nullopt;
}

}  // namespace nhms
